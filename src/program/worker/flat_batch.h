// The binary layout of a `ground` batch between the host and instructflow-worker
// (docs/program-runtime.md): the host's request (per call: index, seed, parameters) and the
// worker's response (per call: a plan or an error), as flat buffers of fixed-width fields in
// the machine's byte order (both ends run on the same machine). Shared by the host library and
// the worker executable; no Python, no JSON. The reader checks every bound: whatever bytes it
// is given, it fails cleanly and never reads outside them.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace ifl::program::flat {

inline constexpr std::uint32_t kRequestMagic = 0x51474649;   // "IFGQ"
inline constexpr std::uint32_t kResponseMagic = 0x52474649;  // "IFGR"

// request:  u32 magic, u32 count, u32 arity, then per call: u64 index, u64 seed, arity × param
// response: u32 magic, u32 count, then per call: u8 status and
//   kPlan:  u32 actions, per action: str name, u32 params, params × param
//   kError: str kind, str message, str traceback, i32 line, str stdout
// param:    u8 tag and kNumber: f64 | kString: str | kPose: 6 × f64 (x, y, z, roll, pitch, yaw)
// str:      u32 length, that many bytes
enum class Tag : std::uint8_t { kNumber = 0, kString = 1, kPose = 2 };
enum class Status : std::uint8_t { kPlan = 0, kError = 1 };

class Writer {
 public:
  void U8(std::uint8_t v) { Raw(&v, sizeof v); }
  void U32(std::uint32_t v) { Raw(&v, sizeof v); }
  void I32(std::int32_t v) { Raw(&v, sizeof v); }
  void U64(std::uint64_t v) { Raw(&v, sizeof v); }
  void F64(double v) { Raw(&v, sizeof v); }
  // Strings longer than 4 GiB cannot occur (the response is capped far below); they would be
  // cut.
  void Str(std::string_view s) {
    const auto n = static_cast<std::uint32_t>(std::min<std::size_t>(s.size(), UINT32_MAX));
    U32(n);
    Raw(s.data(), n);
  }
  // A u32 written now and set later (a count known only at the end).
  std::size_t Placeholder() {
    const std::size_t at = data_.size();
    U32(0);
    return at;
  }
  void Patch(std::size_t at, std::uint32_t v) { std::memcpy(data_.data() + at, &v, sizeof v); }
  void Truncate(std::size_t size) { data_.resize(size); }
  void Clear() { data_.clear(); }
  std::size_t size() const { return data_.size(); }
  const std::string& data() const { return data_; }
  std::string Take() { return std::move(data_); }
  void Raw(const void* p, std::size_t n) { data_.append(static_cast<const char*>(p), n); }

 private:
  std::string data_;
};

// Every read returns false (and reads nothing) when fewer bytes remain than it needs.
class Reader {
 public:
  explicit Reader(std::string_view data) : data_(data) {}
  bool U8(std::uint8_t& v) { return Fixed(&v, sizeof v); }
  bool U32(std::uint32_t& v) { return Fixed(&v, sizeof v); }
  bool I32(std::int32_t& v) { return Fixed(&v, sizeof v); }
  bool U64(std::uint64_t& v) { return Fixed(&v, sizeof v); }
  bool F64(double& v) { return Fixed(&v, sizeof v); }
  bool Str(std::string_view& s) {
    std::uint32_t n = 0;
    if (!U32(n) || n > remaining()) return false;
    s = data_.substr(pos_, n);
    pos_ += n;
    return true;
  }
  std::size_t remaining() const { return data_.size() - pos_; }
  bool done() const { return pos_ == data_.size(); }

 private:
  bool Fixed(void* out, std::size_t n) {
    if (n > remaining()) return false;
    std::memcpy(out, data_.data() + pos_, n);
    pos_ += n;
    return true;
  }

  std::string_view data_;
  std::size_t pos_ = 0;
};

// Smallest encodings, for bounding counts read from a buffer before reserving memory.
inline constexpr std::size_t kMinParamBytes = 1 + 4;   // a tag and an empty string
inline constexpr std::size_t kMinActionBytes = 4 + 4;  // an empty name, no params
inline constexpr std::size_t kMinCallBytes = 8 + 8;    // request: index and seed
inline constexpr std::size_t kMinResultBytes = 1 + 4;  // response: status, no action

}  // namespace ifl::program::flat
