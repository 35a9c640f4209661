// libFuzzer target: the server's decoder of client frames (server/protocol/codec.cpp), the
// first code every byte from /ws reaches, before any hello. Besides "no crash, no leak, no
// undefined behaviour", it checks a property: a frame the decoder accepts re-encodes to a
// frame that decodes again to the same bytes (decode and encode agree).
#include "protocol/codec.hpp"

#include <cstdint>
#include <cstdlib>
#include <span>

using namespace flockxr::protocol;

namespace {

std::span<const std::uint8_t> bytes(const Frame& f) { return {f->data(), f->size()}; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const DecodedFrame decoded = decode_client_frame({data, size});
  if (!decoded.ok()) {
    if (decoded.error().reason.empty()) std::abort();  // every refusal carries a reason
    return 0;
  }
  const Frame once = encode_client(decoded.message());
  const DecodedFrame again = decode_client_frame(bytes(once));
  if (!again.ok()) std::abort();
  const Frame twice = encode_client(again.message());
  if (*once != *twice) std::abort();
  return 0;
}
