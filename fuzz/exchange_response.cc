// The exchange provider's response reader (`exchange:DIR`, docs/llm-exchange.md): a request is
// written, the input is the NNNN.response.md (first byte odd) or NNNN.error.md (even) the
// other side wrote, and the provider reads it back as the model's answer.
#include <cstddef>
#include <cstdint>
#include <system_error>

#include "fuzz_support.h"
#include "llm/exchange_provider.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool error_file = (data[0] & 1) == 0;
  const std::string_view text = ifl::fuzz::AsText(data + 1, size - 1);
  const auto dir = ifl::fuzz::ScratchDir() / "exchange";
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  std::filesystem::create_directories(dir, ec);
  ifl::llm::ExchangeOptions options;
  options.timeout = std::chrono::milliseconds(1000);
  options.poll_interval = std::chrono::milliseconds(0);
  auto provider = ifl::llm::ExchangeProvider::Open(dir, options);
  if (!provider) return 0;
  // The answer to request 0001 is there before the request: the provider finds it at once.
  ifl::fuzz::WriteScratch(error_file ? "exchange/0001.error.md" : "exchange/0001.response.md",
                          text);
  const std::vector<ifl::llm::Message> messages = {ifl::llm::Message::User("Answer.")};
  auto response = (*provider)->Chat(messages, ifl::llm::ChatOptions{});
  if (response) {
    (void)ifl::llm::ResponseToJson(*response).dump();
  } else {
    (void)response.error().ToString();
  }
  return 0;
}
