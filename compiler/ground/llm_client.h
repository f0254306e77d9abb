// An OpenAI-compatible chat-completions client (POST {endpoint}/chat/completions) over
// cpp-httplib, for the llm proposer. http and https endpoints; the key is sent as a bearer token
// when there is one. Deterministic requests: temperature 0.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "compiler/ground/ground.h"

namespace btgc::ground {

struct ChatMessage {
  std::string role;  // "system", "user", "assistant"
  std::string content;
};

class ChatClient {
 public:
  explicit ChatClient(LlmOptions options) : options_(std::move(options)) {}
  // The assistant's reply; nullopt with `error` set when the request fails or the answer is not
  // a chat completion.
  std::optional<std::string> complete(const std::vector<ChatMessage>& messages,
                                      std::string* error) const;
  std::size_t requests() const { return requests_; }

 private:
  LlmOptions options_;
  mutable std::size_t requests_ = 0;
};

}  // namespace btgc::ground
