#include <herdbench/sim/text/json_input.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace herdbench {
namespace {

/// "512 MiB" for whole MiB, else the bytes.
std::string Bytes(std::uintmax_t n) {
  if (n >= (1u << 20) && n % (1u << 20) == 0) {
    return std::to_string(n >> 20) + " MiB";
  }
  return std::to_string(n) + " bytes";
}

/// What a file that is not a regular file is, for the message.
std::string Kind(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

/// Closes a descriptor on every path out.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

JsonInputError::JsonInputError(std::string source, std::string problem)
    : std::runtime_error(source + ": " + problem),
      source_(std::move(source)),
      problem_(std::move(problem)) {}

std::string ReadJsonInputFile(const std::string& path,
                              const std::string& expected,
                              std::uintmax_t max_bytes) {
  const std::string want = "; expected " + expected;
  // O_NONBLOCK: opening a FIFO must not wait for a writer.
  const Descriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
  if (fd.get() < 0) {
    const int error = errno;
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
      throw JsonInputError(path, "is " + Kind(st.st_mode) + want);
    }
    throw JsonInputError(
        path, std::string("cannot open: ") + std::strerror(error) + want);
  }
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) {
    throw JsonInputError(
        path, std::string("cannot read: ") + std::strerror(errno) + want);
  }
  if (!S_ISREG(st.st_mode)) {
    throw JsonInputError(path, "is " + Kind(st.st_mode) +
                                   " (only a regular file is read)" + want);
  }
  const auto too_big = [&](const std::string& size) {
    return JsonInputError(path, "is " + size + ", more than the " +
                                    Bytes(max_bytes) +
                                    " limit of a JSON input" + want);
  };
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) {
    throw too_big(Bytes(static_cast<std::uintmax_t>(st.st_size)));
  }
  // Regular files ignore O_NONBLOCK. The size is a hint only (files in
  // /proc report 0, a file may grow): read at most one byte past the limit.
  std::string text;
  text.reserve(static_cast<std::size_t>(st.st_size));
  char buffer[1 << 16];
  while (true) {
    const ssize_t n = ::read(fd.get(), buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      throw JsonInputError(
          path, std::string("cannot read: ") + std::strerror(errno) + want);
    }
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > max_bytes) throw too_big("larger than that");
  }
  return text;
}

void CheckJsonText(std::string_view text, const std::string& source,
                   std::size_t max_depth, std::uintmax_t max_bytes) {
  if (text.size() > max_bytes) {
    throw JsonInputError(source, "is " + Bytes(text.size()) +
                                     ", more than the " + Bytes(max_bytes) +
                                     " limit of a JSON input");
  }
  std::size_t depth = 0, line = 1, line_start = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    switch (c) {
      case '"':
        in_string = true;
        break;
      case '\n':
        ++line;
        line_start = i + 1;
        break;
      case '[':
      case '{':
        if (++depth > max_depth) {
          throw JsonInputError(
              source, "nested deeper than " + std::to_string(max_depth) +
                          " levels (at line " + std::to_string(line) +
                          ", column " + std::to_string(i - line_start + 1) +
                          "); expected at most " + std::to_string(max_depth) +
                          " levels of arrays and objects");
        }
        break;
      case ']':
      case '}':
        if (depth > 0) --depth;
        break;
      default:
        break;
    }
  }
}

}  // namespace herdbench
