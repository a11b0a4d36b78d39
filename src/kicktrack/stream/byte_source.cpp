#include "kicktrack/stream/byte_source.hpp"

#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <utility>

#include "kicktrack/core/error.hpp"

namespace kt::stream {
namespace {

constexpr std::string_view kTcpPrefix = "tcp://";

constexpr std::array<std::pair<int, speed_t>, 19> kBauds = {{{1200, B1200},
                                                             {2400, B2400},
                                                             {4800, B4800},
                                                             {9600, B9600},
                                                             {19200, B19200},
                                                             {38400, B38400},
                                                             {57600, B57600},
                                                             {115200, B115200},
                                                             {230400, B230400},
                                                             {460800, B460800},
                                                             {500000, B500000},
                                                             {576000, B576000},
                                                             {921600, B921600},
                                                             {1000000, B1000000},
                                                             {1152000, B1152000},
                                                             {1500000, B1500000},
                                                             {2000000, B2000000},
                                                             {3000000, B3000000},
                                                             {4000000, B4000000}}};

[[noreturn]] void fail(const std::string& spec, const std::string& what) { throw InputError({spec, {}, {}}, what); }

int connect_tcp(const std::string& spec) {
  const std::string hostport = spec.substr(kTcpPrefix.size());
  const std::size_t colon = hostport.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == hostport.size())
    fail(spec, "a TCP stream is tcp://HOST:PORT");
  const std::string host = hostport.substr(0, colon), port = hostport.substr(colon + 1);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* res = nullptr;
  if (const int rc = getaddrinfo(host.c_str(), port.c_str(), &hints, &res); rc != 0)
    fail(spec, std::string("cannot resolve the address: ") + gai_strerror(rc));
  int fd = -1;
  int err = 0;
  for (addrinfo* ai = res; ai != nullptr && fd < 0; ai = ai->ai_next) {
    fd = socket(ai->ai_family, ai->ai_socktype | SOCK_CLOEXEC, ai->ai_protocol);
    if (fd < 0) continue;
    if (connect(fd, ai->ai_addr, ai->ai_addrlen) != 0) {
      err = errno;
      ::close(fd);
      fd = -1;
    }
  }
  freeaddrinfo(res);
  if (fd < 0) fail(spec, std::string("cannot connect: ") + std::strerror(err));
  return fd;
}

void configure_serial(int fd, const std::string& spec, const SerialSettings& s) {
  termios tio{};
  if (tcgetattr(fd, &tio) != 0) return;  // not a terminal (a FIFO, a file): read as it is
  cfmakeraw(&tio);
  speed_t speed = B115200;
  for (const auto& [baud, code] : kBauds)
    if (baud == s.baud) speed = code;
  cfsetispeed(&tio, speed);
  cfsetospeed(&tio, speed);
  tio.c_cflag &= ~static_cast<tcflag_t>(CSIZE | PARENB | PARODD | CSTOPB);
  constexpr std::array<tcflag_t, 4> kSizes = {CS5, CS6, CS7, CS8};
  tio.c_cflag |= kSizes[static_cast<std::size_t>(s.framing[0] - '5')] | CLOCAL | CREAD;
  if (s.framing[1] == 'E') tio.c_cflag |= PARENB;
  if (s.framing[1] == 'O') tio.c_cflag |= PARENB | PARODD;
  if (s.framing[2] == '2') tio.c_cflag |= CSTOPB;
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  if (tcsetattr(fd, TCSANOW, &tio) != 0)
    fail(spec, std::string("cannot set the serial line's baud rate and framing: ") + std::strerror(errno));
}

}  // namespace

void SerialSettings::validate() const {
  bool known = false;
  for (const auto& [b, code] : kBauds) known = known || b == baud;
  if (!known) throw InputError({}, "--baud must be a standard rate (1200, 2400, ... 115200, 230400, ... 4000000)");
  const bool ok = framing.size() == 3 && framing[0] >= '5' && framing[0] <= '8' &&
                  (framing[1] == 'N' || framing[1] == 'E' || framing[1] == 'O') &&
                  (framing[2] == '1' || framing[2] == '2');
  if (!ok) throw InputError({}, "--framing must be data bits 5-8, parity N/E/O, stop bits 1-2, e.g. 8N1");
}

ByteSource::ByteSource(const std::string& spec, const SerialSettings& serial) : spec_(spec), serial_(serial) {
  serial_.validate();
  open_now();
}

ByteSource::~ByteSource() { close_now(); }

void ByteSource::open_now() {
  if (spec_ == "-") {
    fd_ = STDIN_FILENO;
  } else if (spec_.starts_with(kTcpPrefix)) {
    fd_ = connect_tcp(spec_);
  } else {
    fd_ = ::open(spec_.c_str(), O_RDONLY | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd_ < 0) fail(spec_, std::string("cannot open the device: ") + std::strerror(errno));
    try {
      configure_serial(fd_, spec_, serial_);
    } catch (...) {
      close_now();
      throw;
    }
  }
}

void ByteSource::close_now() {
  if (fd_ > STDIN_FILENO) ::close(fd_);
  fd_ = -1;
}

bool ByteSource::reopen() {
  close_now();
  try {
    open_now();
    return true;
  } catch (const InputError&) {
    return false;
  }
}

ByteSource::Status ByteSource::read(std::string& buffer, double timeout_s) {
  if (fd_ < 0) return Status::Closed;
  pollfd p{fd_, POLLIN, 0};
  const int rc = poll(&p, 1, static_cast<int>(timeout_s * 1000.0));
  if (rc < 0) return errno == EINTR ? Status::Timeout : Status::Closed;
  if (rc == 0) return Status::Timeout;
  char chunk[65536];
  const ssize_t n = ::read(fd_, chunk, sizeof chunk);
  if (n > 0) {
    buffer.append(chunk, static_cast<std::size_t>(n));
    return Status::Data;
  }
  if (n < 0 && (errno == EAGAIN || errno == EINTR)) return Status::Timeout;
  return Status::Closed;  // 0: end of file or hang-up; < 0: EIO of a vanished device, a reset connection
}

std::size_t ByteSource::pending() const {
  struct stat st {};
  if (fd_ < 0 || fstat(fd_, &st) != 0 || S_ISREG(st.st_mode)) return 0;
  int n = 0;
  return ioctl(fd_, FIONREAD, &n) == 0 && n > 0 ? static_cast<std::size_t>(n) : 0;
}

}  // namespace kt::stream
