#pragma once

// The one take-all loop of the drone link (the server's readers and flockxr-dronesim's): take
// whatever a reader holds, a batch at a time, until a batch comes back short.

#include <dds/dds.h>

#include <cstdint>
#include <functional>
#include <vector>

namespace flockxr::dds {

/// Samples taken per dds_take call.
inline constexpr std::uint32_t kTakeBatch = 16;

/// Calls take_batch() (which takes at most kTakeBatch samples and returns how many, <= 0 for
/// none or an error) until a batch comes back short: every sample the reader held is taken.
template <typename TakeBatch>
void drain(TakeBatch&& take_batch) {
  for (;;) {
    const dds_return_t n = take_batch();
    if (n < static_cast<dds_return_t>(kTakeBatch)) return;
  }
}

/// Takes every available sample of `reader` on Cyclone's loan, calling f(sample) with each
/// valid one (a pointer to the reader type's C struct, valid during the call only).
template <typename F>
void take_all(dds_entity_t reader, F&& f) {
  drain([&]() -> dds_return_t {
    void* samples[kTakeBatch] = {};
    dds_sample_info_t infos[kTakeBatch];
    const dds_return_t n = dds_take(reader, samples, infos, kTakeBatch, kTakeBatch);
    if (n <= 0) return n;
    for (dds_return_t k = 0; k < n; ++k)
      if (infos[k].valid_data) f(static_cast<const void*>(samples[k]));
    dds_return_loan(reader, samples, n);
    return n;
  });
}

/// The same for a reader of Msg: f(const Msg&).
template <typename Msg, typename F>
void take_all_of(dds_entity_t reader, F&& f) {
  take_all(reader, [&](const void* sample) { f(*static_cast<const Msg*>(sample)); });
}

/// Takes every available sample of `reader` in its serialized form (dds_takecdr: Cyclone's
/// own serdata, no copy made by the take): for each valid one, cdr(bytes) with its bytes as
/// received (encapsulation header first, see cdr_bytes()), then f(sample) with the sample
/// deserialized once into a buffer of the reader's type (valid during the call only), as
/// dds_take would have deserialized it. A sample that does not deserialize (out of memory)
/// reaches cdr but not f.
void take_all_cdr(dds_entity_t reader, const std::function<void(std::vector<std::uint8_t>&&)>& cdr,
                  const std::function<void(const void*)>& f);

}  // namespace flockxr::dds
