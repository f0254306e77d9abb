// The stdio transport: a reader thread frames messages into a queue; the main thread hands
// everything queued to the Session as one batch (so a queued $/cancelRequest or a newer edit can
// overtake a request), and publishes diagnostics once no message has come for `debounce`.
#include <condition_variable>
#include <deque>
#include <istream>
#include <mutex>
#include <ostream>
#include <thread>

#include "compiler/lsp/json_rpc.h"
#include "compiler/lsp/lsp.h"

namespace btgc::lsp {

int RunServer(std::istream& in, std::ostream& out, const ServerOptions& options) {
  Session session(options);
  std::mutex mutex;
  std::condition_variable arrived;
  std::deque<std::string> queue;
  bool end_of_input = false;

  std::thread reader([&] {
    while (std::optional<std::string> message = readMessage(in)) {
      std::lock_guard<std::mutex> lock(mutex);
      queue.push_back(std::move(*message));
      arrived.notify_one();
    }
    std::lock_guard<std::mutex> lock(mutex);
    end_of_input = true;
    arrived.notify_one();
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
  // `exit` came (or the input ended): the reader may still be blocked on a read; it holds no
  // resources the process needs, so it is detached rather than joined.
  reader.detach();
  return session.exitCode() < 0 ? 1 : session.exitCode();
}

}  // namespace btgc::lsp
