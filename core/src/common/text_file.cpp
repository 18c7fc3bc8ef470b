#include "kneering/common/text_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "kneering/common/errors.hpp"

namespace kneering {

namespace {

std::string prefix(const std::string& label, const std::string& path) {
  return (label.empty() ? std::string() : label + " ") + "'" + path + "': ";
}

std::string hex_byte(unsigned char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", c);
  return buf;
}

// Length of the UTF-8 sequence starting at s[i] (RFC 3629: no overlongs, no
// surrogates, <= U+10FFFF), or 0 if it is ill-formed.
size_t utf8_length(std::string_view s, size_t i) {
  const auto b = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  if (c < 0x80) return 1;
  size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;
  if (c >= 0xC2 && c <= 0xDF)
    n = 2;
  else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;
    if (c == 0xED) hi = 0x9F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;
  } else
    return 0;
  if (i + n > s.size()) return 0;
  if (b(i + 1) < lo || b(i + 1) > hi) return 0;
  for (size_t k = 2; k < n; ++k)
    if (b(i + k) < 0x80 || b(i + k) > 0xBF) return 0;
  return n;
}

}  // namespace

void require_text(std::string_view text, const std::string& label, const std::string& path) {
  for (size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\f')
      throw InvalidInput(prefix(label, path) + "not a text file (control byte " + hex_byte(c) + " at offset " +
                         std::to_string(i) + ")");
    if (c == 0x7F)
      throw InvalidInput(prefix(label, path) + "not a text file (control byte 0x7F at offset " + std::to_string(i) +
                         ")");
    const size_t n = utf8_length(text, i);
    if (n == 0)
      throw InvalidInput(prefix(label, path) + "not UTF-8 text (byte " + hex_byte(c) + " at offset " +
                         std::to_string(i) + ")");
    i += n;
  }
}

std::string read_text_file(const std::string& path, const std::string& label, std::uintmax_t max_bytes) {
  namespace fs = std::filesystem;
  const std::string where = prefix(label, path);
  if (path.empty()) throw InvalidInput((label.empty() ? std::string("file") : label) + ": the path is empty");
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (st.type() == fs::file_type::not_found) throw InvalidInput(where + "no such file");
  if (ec) throw InvalidInput(where + "cannot access (" + ec.message() + ")");
  if (fs::is_directory(st)) throw InvalidInput(where + "is a directory, not a file");
  if (!fs::is_regular_file(st)) throw InvalidInput(where + "is not a regular file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InvalidInput(where + "cannot read its size (" + ec.message() + ")");
  if (size == 0) throw InvalidInput(where + "is empty");
  if (size > max_bytes)
    throw InvalidInput(where + "is " + std::to_string(size) + " bytes, more than the limit of " +
                       std::to_string(max_bytes) + " bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidInput(where + "cannot open (" + std::strerror(errno) + ")");
  std::string text(static_cast<size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (in.gcount() != static_cast<std::streamsize>(size) || in.bad())
    throw InvalidInput(where + "cannot read (" + std::to_string(in.gcount()) + " of " + std::to_string(size) +
                       " bytes read)");
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);  // UTF-8 byte-order mark
  require_text(text, label, path);
  return text;
}

}  // namespace kneering
