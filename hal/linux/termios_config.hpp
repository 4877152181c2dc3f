// Raw 8N1 termios settings for a tty or pty, shared by the pty link's two ways
// of opening (a new pair, or an existing path).
#pragma once

#include <termios.h>

#include <optional>

namespace autochroma::hal::linux_links {

// The termios speed constant for a standard baud rate (B57600 for 57600...),
// or nullopt when termios has none: plain termios has no arbitrary rates.
std::optional<speed_t> termiosSpeed(int baud);

// Raw mode (cfmakeraw: no echo, no line editing, no CR/LF mapping, no XON/XOFF,
// so every byte value passes through), 8 data bits, no parity, one stop bit,
// no RTS/CTS, modem lines ignored (CLOCAL), VMIN=1/VTIME=0 so that a
// non-blocking read with nothing to read fails with EAGAIN and read() == 0
// means only "hung up". Returns errno, or 0.
int configureRaw8N1(int fd, speed_t speed);

}  // namespace autochroma::hal::linux_links
