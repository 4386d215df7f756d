#pragma once
// The layout of an atlas's record files, shared by their writer and scan (atlas_cells.cpp)
// and their reader (atlas_cell_store.cpp).
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>

#include "gaitscope/sweep/atlas_cells.h"

namespace gaitscope::sweep::atlas_records {

// Record layout, little-endian (the machines MPI runs on): the header, the values
// column-major, the texts (per cell: problem key, NUL, problem, NUL), then the FNV-1a
// checksum of everything before it.
constexpr std::uint32_t kMagic = 0x4b434753; // "GSCK"
constexpr std::uint32_t kRecordVersion = 1;
constexpr std::size_t kHeaderBytes = 32;
constexpr std::uint64_t kMaxTextBytes = std::uint64_t(1) << 34; // sanity bound of a record
constexpr const char* kRecordSuffix = ".cells";

struct RecordHeader {
  std::uint32_t magic = kMagic, version = kRecordVersion;
  std::uint64_t chunk = 0;
  std::uint32_t cells = 0, columns = 0;
  std::uint64_t textBytes = 0;
};
static_assert(sizeof(RecordHeader) == kHeaderBytes);

inline std::uint64_t fnv1a(const unsigned char* bytes, std::size_t size,
                           std::uint64_t hash = 1469598103934665603ull) {
  for (std::size_t i = 0; i < size; ++i)
    hash = (hash ^ bytes[i]) * 1099511628211ull;
  return hash;
}

/// Throws AtlasWriteError: "<what> <path>: <the OS reason>".
[[noreturn]] inline void failed(const std::string& what, const std::filesystem::path& path,
                                int error) {
  throw AtlasWriteError(what + " " + path.string() + ": " +
                        (error ? std::strerror(error) : "unexpected end of file"));
}

} // namespace gaitscope::sweep::atlas_records
