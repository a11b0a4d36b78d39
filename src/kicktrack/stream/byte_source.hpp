#pragma once
// Where a live stream's bytes come from: standard input ("-"), a TCP server
// ("tcp://HOST:PORT", this end connects), or a serial device (any other path:
// USB serial /dev/ttyUSB0, /dev/ttyACM0, Bluetooth SPP /dev/rfcomm0, a pty),
// put in raw mode with the baud rate and framing given (termios(3)).
#include <cstddef>
#include <string>

namespace kt::stream {

struct SerialSettings {
  int baud = 115200;            ///< one of the POSIX rates, 1200 ... 4000000
  std::string framing = "8N1";  ///< data bits 5-8, parity N/E/O, stop bits 1-2
  void validate() const;        ///< throws kt::InputError naming the bad value
};

class ByteSource {
 public:
  /// Opens `spec` (see above). Throws kt::InputError naming it when it cannot
  /// be opened or configured (no such device, connection refused).
  ByteSource(const std::string& spec, const SerialSettings& serial);
  ~ByteSource();
  ByteSource(const ByteSource&) = delete;
  ByteSource& operator=(const ByteSource&) = delete;

  enum class Status { Data, Timeout, Closed };
  /// Waits up to timeout_s for bytes and appends what is there to `buffer`;
  /// Closed: end of file, a hang-up, a read error (a device unplugged, the
  /// peer gone).
  Status read(std::string& buffer, double timeout_s);
  /// Bytes received and not yet read: what a socket, pipe or terminal holds
  /// (FIONREAD); 0 for a regular file on standard input, which is not a stream
  /// that was received, and when nothing is open.
  std::size_t pending() const;

  /// Closes and opens `spec` again; false (and closed) when it cannot be opened yet.
  bool reopen();
  /// Standard input is not reopened: its end is the end of the stream.
  bool reopenable() const { return spec_ != "-"; }
  const std::string& spec() const { return spec_; }

 private:
  void open_now();
  void close_now();
  std::string spec_;
  SerialSettings serial_;
  int fd_ = -1;
};

}  // namespace kt::stream
