#include "dds/take.hpp"

#include "dds/cdr.hpp"

#include <dds/ddsi/ddsi_serdata.h>
#include <dds/ddsi/ddsi_sertype.h>

#include <optional>

namespace flockxr::dds {
namespace {

/// One sample of the reader's type for ddsi_serdata_to_sample, emptied after each use.
class Scratch {
 public:
  explicit Scratch(const ddsi_sertype* type) : type_(type), sample_(ddsi_sertype_alloc_sample(type)) {}
  ~Scratch() { ddsi_sertype_free_sample(type_, sample_, DDS_FREE_ALL); }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;

  const ddsi_sertype* type() const { return type_; }
  void* get() { return sample_; }
  /// Frees what a deserialized sample points to (strings, sequences) and zeroes it.
  void clear() {
    ddsi_sertype_free_sample(type_, sample_, DDS_FREE_CONTENTS);
    ddsi_sertype_zero_sample(type_, sample_);
  }

 private:
  const ddsi_sertype* type_;
  void* sample_;
};

}  // namespace

void take_all_cdr(dds_entity_t reader, const std::function<void(std::vector<std::uint8_t>&&)>& cdr,
                  const std::function<void(const void*)>& f) {
  std::optional<Scratch> scratch;  // of the first sample's type: the reader's
  drain([&]() -> dds_return_t {
    ddsi_serdata* taken[kTakeBatch] = {};
    dds_sample_info_t infos[kTakeBatch];
    const dds_return_t n = dds_takecdr(reader, taken, kTakeBatch, infos, DDS_ANY_STATE);
    if (n <= 0) return n;
    for (dds_return_t k = 0; k < n; ++k) {
      ddsi_serdata* d = taken[k];
      if (infos[k].valid_data) {
        cdr(cdr_bytes(*d));
        if (!scratch || scratch->type() != d->type) scratch.emplace(d->type);
        if (ddsi_serdata_to_sample(d, scratch->get(), nullptr, nullptr)) f(scratch->get());
        scratch->clear();
      }
      ddsi_serdata_unref(d);
    }
    return n;
  });
}

}  // namespace flockxr::dds
