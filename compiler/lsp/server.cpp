// The stdio transport: a reader thread frames messages into a queue; the main thread hands
// everything queued to the Session as one batch (so a queued $/cancelRequest or a newer edit can
// overtake a request), and publishes diagnostics once no message has come for `debounce`.
#include <condition_variable>
#include <deque>
#include <istream>
#include <memory>
#include <mutex>
#include <ostream>
#include <thread>

#include "compiler/lsp/json_rpc.h"
#include "compiler/lsp/lsp.h"

namespace btgc::lsp {

int RunServer(std::istream& in, std::ostream& out, const ServerOptions& options) {
  Session session(options);
  // Shared with the reader thread, which may outlive this function (see the end).
  struct Inbox {
    std::mutex mutex;
    std::condition_variable arrived;
    std::deque<std::string> queue;
    bool end_of_input = false;
  };
  auto inbox = std::make_shared<Inbox>();
  std::mutex& mutex = inbox->mutex;
  std::condition_variable& arrived = inbox->arrived;
  std::deque<std::string>& queue = inbox->queue;
  bool& end_of_input = inbox->end_of_input;

  // std::cin is tied to std::cout: every read would flush `out` from the reader thread while
  // the main thread writes to it, a data race on the stream buffer that can garble or drop a
  // message (a publishDiagnostics lost under load). Only the main thread touches `out`.
  in.tie(nullptr);
  std::thread reader([inbox, &in] {
    while (std::optional<std::string> message = readMessage(in)) {
      std::lock_guard<std::mutex> lock(inbox->mutex);
      inbox->queue.push_back(std::move(*message));
      inbox->arrived.notify_one();
    }
    std::lock_guard<std::mutex> lock(inbox->mutex);
    inbox->end_of_input = true;
    inbox->arrived.notify_one();
  });

  auto send = [&](const std::vector<std::string>& messages) {
    for (const std::string& m : messages) writeMessage(out, m);
  };
  auto last_message = std::chrono::steady_clock::now();
  while (session.exitCode() < 0) {
    std::vector<std::string> batch;
    {
      std::unique_lock<std::mutex> lock(mutex);
      auto ready = [&] { return !queue.empty() || end_of_input; };
      if (session.hasPendingDiagnostics()) {
        if (!arrived.wait_until(lock, last_message + options.debounce, ready)) {
          lock.unlock();
          send(session.idle());
          continue;
        }
      } else {
        arrived.wait(lock, ready);
      }
      if (queue.empty() && end_of_input) break;
      batch.assign(std::make_move_iterator(queue.begin()), std::make_move_iterator(queue.end()));
      queue.clear();
    }
    last_message = std::chrono::steady_clock::now();
    send(session.receive(batch));
  }
  // `exit` came (or the input ended). Editors close the server's stdin after `exit`, so the reader
  // normally reaches the end of the input at once and is joined; one still blocked on a read
  // after a moment is detached (it owns a share of the inbox, and the process is about to end).
  {
    std::unique_lock<std::mutex> lock(mutex);
    arrived.wait_for(lock, std::chrono::milliseconds(500), [&] { return end_of_input; });
  }
  bool ended;
  {
    std::lock_guard<std::mutex> lock(mutex);
    ended = end_of_input;
  }
  if (ended) reader.join();
  else reader.detach();
  return session.exitCode() < 0 ? 1 : session.exitCode();
}

}  // namespace btgc::lsp
