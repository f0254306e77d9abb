// The llm proposer against a local OpenAI-compatible server that replays recorded answers: the
// requests it sends, answers that do not check sent back with our diagnostics, and failures of
// the endpoint reported instead of crashing or hanging.
#include "compiler/ground/llm_proposer.h"

#include <doctest/doctest.h>

#include <chrono>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include <httplib.h>

#include "compiler/base/file_system.h"
#include "compiler/check/check.h"
#include "compiler/ground/ground.h"
#include "compiler/ground/testing/ground_test_util.h"
#include "compiler/ground/testing/tabletop_world.h"

namespace btgc::ground {
namespace {

using nlohmann::json;

// Serves POST /v1/chat/completions from a list of recorded assistant answers, in order (the
// last one repeats), and keeps every request body.
class ReplayServer {
 public:
  explicit ReplayServer(std::vector<std::string> answers) : answers_(std::move(answers)) {
    server_.Post("/v1/chat/completions", [this](const httplib::Request& req, httplib::Response& res) {
      std::lock_guard<std::mutex> lock(mutex_);
      requests_.push_back(json::parse(req.body));
      authorization_ = req.get_header_value("Authorization");
      const std::string& answer = answers_[std::min(served_++, answers_.size() - 1)];
      json reply{{"id", "replay"},
                 {"object", "chat.completion"},
                 {"choices", json::array({{{"index", 0},
                                            {"message", {{"role", "assistant"}, {"content", answer}}},
                                            {"finish_reason", "stop"}}})}};
      res.set_content(reply.dump(), "application/json");
    });
    port_ = server_.bind_to_any_port("127.0.0.1");
    thread_ = std::thread([this] { server_.listen_after_bind(); });
    // The socket listens from bind_to_any_port on; wait for the accept loop so stop() ends it.
    while (!server_.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ~ReplayServer() {
    server_.stop();
    thread_.join();
  }
  std::string endpoint() const { return "http://127.0.0.1:" + std::to_string(port_) + "/v1"; }
  std::vector<json> requests() {
    std::lock_guard<std::mutex> lock(mutex_);
    return requests_;
  }
  std::string authorization() {
    std::lock_guard<std::mutex> lock(mutex_);
    return authorization_;
  }

 private:
  httplib::Server server_;
  std::thread thread_;
  int port_ = 0;
  std::mutex mutex_;
  std::vector<std::string> answers_;
  std::size_t served_ = 0;
  std::vector<json> requests_;
  std::string authorization_;
};

const char* kHoles = R"(
action Pick(r: arm, x: block, s: surface) { pre: ?; add: ?; del: ?; policy: top_grasp; }
action Stack(r: arm, x: block, s: block) { pre: ?; add: ?; del: ?; policy: place_on; }
)";

// What a chat model answered for the Blocks holes (in a fence, with prose around it).
const char* kRightAnswer = R"(Here are the action models:
```btg
action Pick(r: arm, x: block, s: surface) {
  pre: HandEmpty(r), On(x, s), Clear(x);
  add: Holding(r, x), Clear(s);
  del: HandEmpty(r), On(x, s);
  policy: top_grasp;
}
action Stack(r: arm, x: block, s: block) {
  pre: Holding(r, x), Clear(s);
  add: On(x, s), HandEmpty(r);
  del: Holding(r, x), Clear(s);
  policy: place_on;
}
```
These let every tower be built.)";

// An answer with a predicate the vocabulary does not have.
const char* kMisspelledAnswer = R"(```
action Pick(r: arm, x: block, s: surface) {
  pre: HandEmpty(r), On(x, s), Clear(x);
  add: Holdin(r, x), Clear(s);
  del: HandEmpty(r), On(x, s);
  policy: top_grasp;
}
```)";

// The input as a file the proposer can re-read to check its answers against.
struct Input {
  RealFileSystem real;
  OverlayFileSystem fs{&real};
  std::string root = std::string(BTGC_SOURCE_ROOT) + "/tests/llm_test_input.btg";
  std::shared_ptr<const model::Domain> domain;

  explicit Input(const std::string& text) {
    fs.set(root, text);
    SourceMap sources;
    DiagnosticSink diags;
    CheckResult checked = Check(root, fs, sources, options(), diags);
    REQUIRE(checked.domain);
    domain = checked.domain;
  }
  CheckOptions options() const {
    CheckOptions o;
    o.import_paths = {std::string(BTGC_SOURCE_ROOT) + "/stdlib"};
    return o;
  }
  GroundOptions groundOptions(const std::string& endpoint) const {
    GroundOptions g;
    g.proposer = ProposerKind::Llm;
    g.llm.endpoint = endpoint;
    g.llm.model = "gpt-4o";
    g.llm.api_key = "test-key";
    g.llm.timeout_seconds = 10;
    g.llm.fs = &fs;
    g.llm.root = root;
    g.llm.import_paths = options().import_paths;
    return g;
  }
};

GroundResult groundWith(const Input& input, const GroundOptions& options) {
  testing::TabletopWorld world(*input.domain);
  testing::FakeTrialRunner runner(world);
  return Ground(*input.domain, runner, options);
}

std::string userText(const json& request, std::size_t message) {
  return request["messages"][message]["content"].get<std::string>();
}

TEST_CASE("Blocks grounds from an llm's answer, verified by the engine's own trials") {
  Input input(testing::blocksWith(kHoles));
  ReplayServer server({kRightAnswer});
  GroundResult r = groundWith(input, input.groundOptions(server.endpoint()));
  for (const std::string& n : r.notes) INFO(n);
  CHECK(r.complete);
  CHECK(r.consistent);
  CHECK(r.candidates_verified >= 2);
  std::vector<json> requests = server.requests();
  REQUIRE(!requests.empty());
  // The request is an OpenAI chat completion with the task set, the vocabulary and the holes.
  CHECK(requests[0]["model"] == "gpt-4o");
  CHECK(requests[0]["temperature"] == 0);
  CHECK(requests[0]["messages"][0]["role"] == "system");
  const std::string prompt = userText(requests[0], 1);
  INFO(prompt);
  CHECK(prompt.find("Goal hard: On(a, c), On(c, b), On(b, d)") != std::string::npos);
  CHECK(prompt.find("- Holding(r: arm, x: movable)") != std::string::npos);
  CHECK(prompt.find("action Stack(r: arm, x: block, s: block)") != std::string::npos);
  CHECK(server.authorization() == "Bearer test-key");
}

TEST_CASE("an answer that does not check goes back with the checker's diagnostics") {
  Input input(testing::blocksWith(kHoles));
  ReplayServer server({kMisspelledAnswer, kRightAnswer});
  GroundResult r = groundWith(input, input.groundOptions(server.endpoint()));
  CHECK(r.complete);
  std::vector<json> requests = server.requests();
  REQUIRE(requests.size() >= 2);
  // The retry carries the conversation: the bad answer, then what our front end said about it.
  const json& retry = requests[1]["messages"];
  REQUIRE(retry.size() == 4);
  CHECK(retry[2]["role"] == "assistant");
  CHECK(retry[2]["content"] == kMisspelledAnswer);
  const std::string feedback = retry[3]["content"].get<std::string>();
  INFO(feedback);
  CHECK(feedback.find("line 3 of your answer") != std::string::npos);
  CHECK(feedback.find("Holdin") != std::string::npos);
  CHECK(feedback.find("Holding") != std::string::npos);  // the did-you-mean hint
}

TEST_CASE("an answer that reorders parameters, keeps holes or declares no action is refused") {
  Input input(testing::blocksWith(kHoles));
  ReplayServer server({""});
  GroundOptions options = input.groundOptions(server.endpoint());
  testing::TabletopWorld world(*input.domain);
  testing::FakeTrialRunner runner(world);
  GroundingContext ctx(*input.domain, runner, options, nullptr);
  CheckedAnswer renamed = checkAnswer(ctx, options.llm, R"(
action Stack(r: arm, s: block, x: block) {
  pre: Holding(r, x), Clear(s); add: On(x, s); del: Holding(r, x); policy: place_on;
})");
  INFO(renamed.diagnostics);
  CHECK(renamed.models.empty());
  CHECK(renamed.diagnostics.find("Stack must keep its parameters") != std::string::npos);
  CheckedAnswer other = checkAnswer(ctx, options.llm, R"(
action Toss(r: arm, x: block, s: surface) {
  pre: Holding(r, x); add: On(x, s); del: Holding(r, x); policy: place_on;
})");
  CHECK(other.models.empty());
  CHECK(other.diagnostics.find("there is no action Toss to write") != std::string::npos);
  CheckedAnswer none = checkAnswer(ctx, options.llm, "I cannot help with that.");
  CHECK(none.diagnostics == "the answer declares no action");
  CheckedAnswer holes = checkAnswer(ctx, options.llm, R"(
action Pick(r: arm, x: block, s: surface) { pre: ?; add: Holding(r, x); del: ?; policy: top_grasp; })");
  CHECK(holes.models.empty());
  CHECK(holes.diagnostics.find("still has a hole") != std::string::npos);
}

TEST_CASE("an endpoint that does not answer ends grounding with a note, not a crash") {
  Input input(testing::blocksWith(kHoles));
  GroundOptions options;
  {
    ReplayServer server({kRightAnswer});
    options = input.groundOptions(server.endpoint());
  }  // the server is gone: its port refuses connections
  options.llm.timeout_seconds = 2;
  GroundResult r = groundWith(input, options);
  CHECK_FALSE(r.complete);
  bool noted = false;
  for (const std::string& n : r.notes) noted = noted || n.find("llm: no answer from") == 0;
  CHECK(noted);
}

}  // namespace
}  // namespace btgc::ground
