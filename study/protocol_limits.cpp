// A single pass over the raw protocol text that tracks where it is (the JSON path) without
// building anything: the only allocation is one frame per nesting level, bounded by the limit.
#include "study/protocol_limits.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "study/protocol.hpp"

namespace study {

namespace {

struct Frame {
  bool is_array = false;
  std::size_t index = 0;   // arrays: the element being read
  std::string key;         // objects: the member being read
  bool expect_key = false; // objects: the next string is a key
};

std::string path_of(const std::vector<Frame>& frames, std::size_t count) {
  std::string path;
  for (std::size_t k = 0; k < count; ++k)
    path = frames[k].is_array ? path + "[" + std::to_string(frames[k].index) + "]" : detail::join(path, frames[k].key);
  return path;
}

// The first bytes of an over-long key, cut at a UTF-8 character boundary, with an ellipsis.
std::string shortened(std::string_view key) {
  std::size_t n = std::min<std::size_t>(key.size(), 32);
  while (n > 0 && n < key.size() && (static_cast<unsigned char>(key[n]) & 0xC0) == 0x80) --n;
  return std::string(key.substr(0, n)) + "…";
}

[[noreturn]] void refuse(const std::string& path, const std::string& reason) {
  throw ProtocolError(path, std::nullopt, reason);
}

}  // namespace

void check_text_limits(std::string_view text) {
  if (text.size() > ReaderLimits::file_bytes)
    refuse("", "the file has " + std::to_string(text.size()) + " bytes: a protocol may have at most " +
                   std::to_string(ReaderLimits::file_bytes) + " (1 MiB)");
  std::vector<Frame> frames;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') {
      std::size_t end = i + 1;
      while (end < text.size() && text[end] != '"') end += text[end] == '\\' ? 2 : 1;
      end = std::min(end, text.size());
      const std::size_t length = end - i - 1;
      const bool is_key = !frames.empty() && !frames.back().is_array && frames.back().expect_key;
      // A bare string outside any object is not a protocol: the object check refuses it later.
      if (length > ReaderLimits::string_bytes && !frames.empty()) {
        std::string where = path_of(frames, is_key ? frames.size() - 1 : frames.size());
        if (where.empty()) where = shortened(text.substr(i + 1, length));  // a top-level key names itself
        refuse(where, std::string(is_key ? "a key" : "a string") + " of " + std::to_string(length) +
                          " bytes: at most " + std::to_string(ReaderLimits::string_bytes) + " are allowed");
      }
      if (is_key) {
        frames.back().key = std::string(text.substr(i + 1, length));
        frames.back().expect_key = false;
      }
      i = end;
    } else if (c == '{' || c == '[') {
      if (frames.size() >= static_cast<std::size_t>(ReaderLimits::depth))
        refuse(path_of(frames, frames.size()), "nested deeper than " + std::to_string(ReaderLimits::depth) +
                                                   " levels of objects and arrays (a protocol needs at most 5)");
      frames.push_back({c == '[', 0, {}, c == '{'});
    } else if (c == '}' || c == ']') {
      if (!frames.empty()) frames.pop_back();
    } else if (c == ',' && !frames.empty()) {
      Frame& top = frames.back();
      if (!top.is_array) {
        top.expect_key = true;
      } else if (++top.index >= ReaderLimits::array_elements && frames.size() > 1) {  // a top-level array is no protocol
        refuse(path_of(frames, frames.size() - 1), "an array of more than " +
                                                       std::to_string(ReaderLimits::array_elements) +
                                                       " elements: at most " +
                                                       std::to_string(ReaderLimits::array_elements) + " are allowed");
      }
    }
  }
}

}  // namespace study
