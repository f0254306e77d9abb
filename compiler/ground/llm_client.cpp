#include "compiler/ground/llm_client.h"

#include <nlohmann/json.hpp>

#include <httplib.h>

namespace btgc::ground {

using nlohmann::json;

std::optional<std::string> ChatClient::complete(const std::vector<ChatMessage>& messages,
                                                std::string* error) const {
  ++requests_;
  auto fail = [&](const std::string& why) -> std::optional<std::string> {
    if (error) *error = why;
    return std::nullopt;
  };
  // "http://host:port/v1" -> "http://host:port" and "/v1".
  const std::string& endpoint = options_.endpoint;
  std::size_t scheme = endpoint.find("://");
  if (scheme == std::string::npos) return fail("--llm-endpoint " + endpoint + " has no scheme (http:// or https://)");
  std::size_t path_at = endpoint.find('/', scheme + 3);
  std::string host = endpoint.substr(0, path_at);
  std::string path = path_at == std::string::npos ? "" : endpoint.substr(path_at);
  while (!path.empty() && path.back() == '/') path.pop_back();
  path += "/chat/completions";

  httplib::Client client(host);
  auto seconds = static_cast<time_t>(options_.timeout_seconds);
  client.set_connection_timeout(10, 0);
  client.set_read_timeout(seconds, 0);
  client.set_write_timeout(seconds, 0);
  httplib::Headers headers;
  if (!options_.api_key.empty()) headers.emplace("Authorization", "Bearer " + options_.api_key);

  json body{{"model", options_.model}, {"temperature", 0}, {"messages", json::array()}};
  for (const ChatMessage& m : messages)
    body["messages"].push_back({{"role", m.role}, {"content", m.content}});
  httplib::Result r = client.Post(path.c_str(), headers, body.dump(), "application/json");
  if (!r) return fail("no answer from " + host + ": " + httplib::to_string(r.error()));
  if (r->status != 200)
    return fail(host + path + " answered HTTP " + std::to_string(r->status) + ": " +
                r->body.substr(0, 300));
  json reply = json::parse(r->body, nullptr, false);
  if (reply.is_discarded() || !reply.contains("choices") || reply["choices"].empty())
    return fail("the answer is not a chat completion: " + r->body.substr(0, 300));
  const json& message = reply["choices"][0].value("message", json::object());
  if (!message.contains("content") || !message["content"].is_string())
    return fail("the chat completion has no text content");
  return message["content"].get<std::string>();
}

}  // namespace btgc::ground
