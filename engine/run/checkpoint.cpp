#include "engine/run/checkpoint.hpp"

#include <bit>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#include "contract/atomic_file.hpp"

namespace engine {

namespace {

static_assert(std::endian::native == std::endian::little, "the checkpoint format is little-endian");

constexpr char magic[8] = {'A', 'V', 'S', 'C', 'K', 'P', 'T', '\n'};
constexpr std::uint32_t format_version = 1;
constexpr std::uint32_t kind_fluid = 1;  // fluid-only: blocks fluid, extra
constexpr std::uint32_t kind_valve = 2;  // FSI: blocks fluid, structure, coupling, extra
constexpr std::size_t header_bytes = 8 + 4 + 4 + 8 + 8 + 8;  // magic .. block count

std::uint64_t fnv1a(const char* data, std::size_t size) {
  std::uint64_t hash = 14695981039346656037ull;
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= static_cast<unsigned char>(data[i]);
    hash *= 1099511628211ull;
  }
  return hash;
}

template <class T>
void put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

template <class T>
T get(const std::string& in, std::size_t offset) {
  T value;
  std::memcpy(&value, in.data() + offset, sizeof(T));
  return value;
}

std::string encode(std::uint32_t kind, long step, std::uint64_t vertices,
                   const std::vector<std::span<const double>>& blocks) {
  std::string out(magic, sizeof magic);
  put<std::uint32_t>(out, format_version);
  put<std::uint32_t>(out, kind);
  put<std::int64_t>(out, step);
  put<std::uint64_t>(out, vertices);
  put<std::uint64_t>(out, blocks.size());
  for (const auto& b : blocks) put<std::uint64_t>(out, b.size());
  for (const auto& b : blocks) out.append(reinterpret_cast<const char*>(b.data()), b.size() * sizeof(double));
  put<std::uint64_t>(out, fnv1a(out.data(), out.size()));
  return out;
}

void write_bytes(const std::filesystem::path& file, const std::string& bytes) {
  contract::write_file_atomically(file, bytes);
}

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& reason) {
  throw CheckpointError("checkpoint " + file.string() + ": " + reason);
}

struct Decoded {
  long step = 0;
  std::vector<std::vector<double>> blocks;
};

Decoded decode(const std::filesystem::path& file, std::uint32_t expected_kind, std::uint64_t vertices) {
  errno = 0;
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(file, std::string("cannot open: ") + (errno ? std::strerror(errno) : "unknown I/O error"));
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) fail(file, "read failed");
  if (bytes.size() < sizeof magic || std::memcmp(bytes.data(), magic, sizeof magic) != 0)
    fail(file, "not a checkpoint of this engine (wrong magic)");
  if (bytes.size() < header_bytes + 8)
    fail(file, "truncated (" + std::to_string(bytes.size()) + " bytes, shorter than the header)");
  const auto version = get<std::uint32_t>(bytes, 8);
  if (version != format_version)
    fail(file, "format version " + std::to_string(version) + ", this engine reads version " +
                   std::to_string(format_version));
  const std::size_t body = bytes.size() - 8;
  if (get<std::uint64_t>(bytes, body) != fnv1a(bytes.data(), body))
    fail(file, "checksum mismatch (the file is corrupted or truncated)");
  const auto kind = get<std::uint32_t>(bytes, 12);
  const auto kind_name = [](std::uint32_t k) {
    return k == kind_fluid ? std::string("fluid-only") : k == kind_valve ? std::string("valve (FSI)") : "unknown (" + std::to_string(k) + ")";
  };
  if (kind != expected_kind)
    fail(file, "a " + kind_name(kind) + " checkpoint, but this is a " + kind_name(expected_kind) + " run");
  Decoded d;
  d.step = static_cast<long>(get<std::int64_t>(bytes, 16));
  if (d.step < 0) fail(file, "negative step " + std::to_string(d.step));
  const auto stored_vertices = get<std::uint64_t>(bytes, 24);
  if (stored_vertices != vertices)
    fail(file, "written for a mesh of " + std::to_string(stored_vertices) + " vertices, this run's mesh has " +
                   std::to_string(vertices) + " (another mesh)");
  const auto count = get<std::uint64_t>(bytes, 32);
  const std::uint64_t expected_blocks = expected_kind == kind_valve ? 4 : 2;
  if (count != expected_blocks)
    fail(file, std::to_string(count) + " blocks, expected " + std::to_string(expected_blocks));
  std::size_t offset = header_bytes + 8 * count;
  if (offset > body) fail(file, "inconsistent sizes (block table beyond the end)");
  std::uint64_t total = 0;
  for (std::uint64_t b = 0; b < count; ++b) {
    const auto n = get<std::uint64_t>(bytes, header_bytes + 8 * b);
    if (n > (body - offset) / sizeof(double)) fail(file, "inconsistent sizes (block beyond the end)");
    total += n;
  }
  if (offset + total * sizeof(double) != body)
    fail(file, "inconsistent sizes (" + std::to_string(body - offset) + " payload bytes for " +
                   std::to_string(total) + " values)");
  for (std::uint64_t b = 0; b < count; ++b) {
    const auto n = get<std::uint64_t>(bytes, header_bytes + 8 * b);
    std::vector<double> values(n);
    if (n) std::memcpy(values.data(), bytes.data() + offset, n * sizeof(double));
    offset += n * sizeof(double);
    d.blocks.push_back(std::move(values));
  }
  return d;
}

}  // namespace

void write_checkpoint(const std::filesystem::path& file, const FsiSolver& fsi, long step,
                      std::span<const double> extra) {
  require(step >= 0, "checkpoint step", static_cast<double>(step), "must be non-negative");
  const std::vector<double> fluid = fsi.fluid().checkpoint_data();
  const std::vector<double> structure = fsi.structure().checkpoint_data();
  const std::vector<double> coupling = fsi.checkpoint_data();
  write_bytes(file, encode(kind_valve, step, static_cast<std::uint64_t>(fsi.fluid().mesh().num_vertices()),
                           {fluid, structure, coupling, extra}));
}

void write_checkpoint(const std::filesystem::path& file, const FluidSolver& fluid, long step,
                      std::span<const double> extra) {
  require(step >= 0, "checkpoint step", static_cast<double>(step), "must be non-negative");
  const std::vector<double> state = fluid.checkpoint_data();
  write_bytes(file, encode(kind_fluid, step, static_cast<std::uint64_t>(fluid.mesh().num_vertices()), {state, extra}));
}

CheckpointContent read_checkpoint(const std::filesystem::path& file, FsiSolver& fsi) {
  Decoded d = decode(file, kind_valve, static_cast<std::uint64_t>(fsi.fluid().mesh().num_vertices()));
  try {
    fsi.restore_checkpoint_data(d.blocks[0], d.blocks[1], d.blocks[2]);
  } catch (const Error& e) {
    fail(file, std::string("does not match this run: ") + e.what());
  }
  return {d.step, std::move(d.blocks[3])};
}

CheckpointContent read_checkpoint(const std::filesystem::path& file, FluidSolver& fluid) {
  Decoded d = decode(file, kind_fluid, static_cast<std::uint64_t>(fluid.mesh().num_vertices()));
  try {
    fluid.restore_checkpoint_data(d.blocks[0]);
  } catch (const Error& e) {
    fail(file, std::string("does not match this run: ") + e.what());
  }
  return {d.step, std::move(d.blocks[1])};
}

}  // namespace engine
