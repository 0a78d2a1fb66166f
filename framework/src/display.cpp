#include "kinelab/host/display.hpp"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/random.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <stdexcept>
#include <thread>
#include <vector>

extern char** environ;

namespace kinelab::host {
namespace {

// The running VirtualDisplay's server, for the signal handler (kill_virtual_display_for_exit).
std::atomic<pid_t> running_server{-1};
static_assert(std::atomic<pid_t>::is_always_lock_free, "the signal handler needs a lock-free pid");

[[noreturn]] void fail(const std::string& what) { throw std::runtime_error("cannot start a virtual display: " + what); }

std::string errno_text() { return std::strerror(errno); }

std::optional<std::string> env(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::optional<std::string>(v) : std::nullopt;
}

void restore_env(const char* name, const std::optional<std::string>& value) {
  if (value) ::setenv(name, value->c_str(), 1);
  else ::unsetenv(name);
}

/// An Xauthority file with one FamilyWild entry (any address, any display number) holding a
/// fresh MIT-MAGIC-COOKIE-1: the server reads it with -auth, clients find it by XAUTHORITY.
/// Format (libXau): per field a 16-bit big-endian length, then the bytes; family first.
using Cookie = std::array<unsigned char, 16>;
const std::string kCookieName = "MIT-MAGIC-COOKIE-1";

Cookie write_cookie_file(const std::filesystem::path& file) {
  Cookie cookie;
  if (::getrandom(cookie.data(), cookie.size(), 0) != static_cast<ssize_t>(cookie.size()))
    fail("no random bytes for the X cookie");
  std::string bytes;
  auto u16 = [&](std::size_t v) { bytes += static_cast<char>((v >> 8) & 0xff), bytes += static_cast<char>(v & 0xff); };
  auto field = [&](const void* p, std::size_t n) { u16(n), bytes.append(static_cast<const char*>(p), n); };
  u16(0xffff);        // FamilyWild
  field("", 0);       // address
  field("", 0);       // display number: any
  field(kCookieName.data(), kCookieName.size());
  field(cookie.data(), cookie.size());
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) fail("cannot create " + file.string() + ": " + errno_text());
  const bool ok = ::write(fd, bytes.data(), bytes.size()) == static_cast<ssize_t>(bytes.size());
  ::close(fd);
  if (!ok) fail("cannot write " + file.string());
  return cookie;
}

/// Opens an X connection to display `number` over its local socket and completes the
/// connection setup (X11 protocol, section 8: byte order, version 11.0, the cookie). The host
/// holds it for the life of the server, which was started with -terminate: it never resets
/// while the run lasts (no client leaving can reset it under a later stage), and it exits by
/// itself when this process ends in any way, SIGKILL and abort included, since the kernel
/// closes the connection. Returns -1 and sets `why` when it fails.
int hold_connection(const std::string& number, const Cookie& cookie, std::string& why) {
  const std::string path = "/tmp/.X11-unix/X" + number;
  for (const bool abstract : {false, true}) {  // the file, then Linux's abstract name
    const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0) return why = "socket: " + errno_text(), -1;
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::memcpy(addr.sun_path + (abstract ? 1 : 0), path.c_str(), path.size());
    const auto len = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + path.size() + (abstract ? 1 : 0));
    if (::connect(fd, reinterpret_cast<const sockaddr*>(&addr), len) != 0) {
      why = "cannot connect to " + path + ": " + errno_text();
      ::close(fd);
      continue;
    }
    auto pad4 = [](std::string& s) { s.append((4 - s.size() % 4) % 4, '\0'); };
    std::string setup = {'l', 0, 11, 0, 0, 0};  // little-endian, major 11, minor 0 (16-bit LE)
    setup += static_cast<char>(kCookieName.size()), setup += '\0';
    setup += static_cast<char>(cookie.size()), setup += '\0';
    setup += std::string(2, '\0');
    std::string name = kCookieName, data(cookie.begin(), cookie.end());
    pad4(name), pad4(data);
    setup += name + data;
    unsigned char reply[8] = {};
    std::size_t got = 0;
    const bool sent = ::send(fd, setup.data(), setup.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(setup.size());
    while (sent && got < sizeof reply) {
      const ssize_t n = ::recv(fd, reply + got, sizeof reply - got, 0);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      got += static_cast<std::size_t>(n);
    }
    if (got == sizeof reply && reply[0] == 1) return fd;  // 1: Success
    why = got == sizeof reply ? "the X server refused the connection" : "no X connection setup reply";
    ::close(fd);
    return -1;
  }
  return -1;
}

/// The last non-empty line of Xvfb's stderr, for an error message.
std::string last_line(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last.empty() ? "" : " (Xvfb: " + last + ")";
}

/// Stops `pid`: SIGTERM, then SIGKILL when it has not exited after 2 s; always reaps it.
void stop_and_reap(pid_t pid) {
  ::kill(pid, SIGTERM);
  for (int i = 0; i < 200; ++i) {  // 200 x 10 ms
    const pid_t r = ::waitpid(pid, nullptr, WNOHANG);
    if (r == pid || (r < 0 && errno != EINTR)) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(pid, SIGKILL);
  while (::waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
  }
}

std::string exit_text(int status) {
  if (WIFEXITED(status)) return "Xvfb exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "Xvfb was killed by signal " + std::to_string(WTERMSIG(status));
  return "Xvfb stopped";
}

/// Removes the folders `kinelab-xvfb-<pid>-*` in `tmp` that a kinelab process left when it
/// ended without its destructors (SIGKILL, a second Ctrl-C): those of processes that no
/// longer exist and are this user's.
void sweep_stale_folders(const std::filesystem::path& tmp) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(tmp, ec)) {
    const std::string name = entry.path().filename().string();
    const std::string prefix = "kinelab-xvfb-";
    if (name.rfind(prefix, 0) != 0) continue;
    const auto dash = name.find('-', prefix.size());
    if (dash == std::string::npos) continue;
    const std::string pid_text = name.substr(prefix.size(), dash - prefix.size());
    if (pid_text.empty() || !std::all_of(pid_text.begin(), pid_text.end(), [](char c) { return c >= '0' && c <= '9'; }))
      continue;
    struct stat st {};
    if (::lstat(entry.path().c_str(), &st) != 0 || !S_ISDIR(st.st_mode) || st.st_uid != ::getuid()) continue;
    const long pid = std::strtol(pid_text.c_str(), nullptr, 10);
    if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) std::filesystem::remove_all(entry.path(), ec);
  }
}

/// Closes a descriptor when it goes out of scope.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

bool display_available() {
  for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY"}) {
    const char* value = std::getenv(name);
    if (value && *value) return true;
  }
  return false;
}

bool x_display_available() {
  const char* value = std::getenv("DISPLAY");
  return value && *value;
}

std::optional<std::filesystem::path> find_in_path(const std::string& name) {
  const auto path = env("PATH");
  if (!path) return std::nullopt;
  std::size_t start = 0;
  while (start <= path->size()) {
    const auto end = std::min(path->find(':', start), path->size());
    const std::string dir = path->substr(start, end - start);
    if (!dir.empty()) {
      const std::filesystem::path candidate = std::filesystem::path(dir) / name;
      std::error_code ec;
      if (std::filesystem::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    start = end + 1;
  }
  return std::nullopt;
}

std::string virtual_display_advice() {
  return "run it under a virtual display, `xvfb-run -a kinelab run ...`, or install Xvfb (Debian: apt-get install "
         "xvfb xauth) and kinelab starts one itself";
}

std::unique_ptr<VirtualDisplay> virtual_display_unless_x(const std::string& needs) {
  if (x_display_available()) return nullptr;
  const auto xvfb = find_in_path("Xvfb");
  if (!xvfb)
    throw std::runtime_error(needs + " need a display, there is none and no Xvfb on PATH: " + virtual_display_advice());
  try {
    return VirtualDisplay::start(*xvfb);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string(e.what()) + "; or " + virtual_display_advice());
  }
}

std::unique_ptr<VirtualDisplay> VirtualDisplay::start(const std::filesystem::path& xvfb,
                                                      std::chrono::milliseconds timeout) {
  std::unique_ptr<VirtualDisplay> d(new VirtualDisplay());
  const auto tmp = std::filesystem::temp_directory_path();
  sweep_stale_folders(tmp);
  // Named with this process's pid, so a later run can tell a folder left behind (above).
  std::string dir_template = (tmp / ("kinelab-xvfb-" + std::to_string(::getpid()) + "-XXXXXX")).string();
  if (!::mkdtemp(dir_template.data())) fail("cannot create a folder in " + std::filesystem::temp_directory_path().string() + ": " + errno_text());
  d->dir_ = dir_template;  // from here on the destructor removes it
  const auto cookie = d->dir_ / "Xauthority";
  const auto log = d->dir_ / "xvfb.log";
  const Cookie secret = write_cookie_file(cookie);

  // Xvfb writes its display number and a newline to this pipe once it accepts clients.
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) fail("pipe: " + errno_text());
  Fd read_end{fds[0]}, write_end{fds[1]};
  const int child_fd = std::max({fds[0], fds[1], 2}) + 1;  // never the pipe's own numbers

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  // First the pipe (dup2 clears FD_CLOEXEC; before the opens, in case it is 0, 1 or 2 because
  // this process was started with one of those closed), then stdin/stdout to /dev/null and
  // stderr to a file whose last line an error message quotes.
  posix_spawn_file_actions_adddup2(&actions, write_end.fd, child_fd);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  // Its own process group: a Ctrl-C on the terminal asks kinelab to stop the running stage
  // gracefully, and must not take the X server away from under that stage.
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);

  const std::vector<std::string> args{xvfb.string(), "-displayfd", std::to_string(child_fd), "-auth", cookie.string(),
                                      "-nolisten", "tcp", "-terminate", "-screen", "0", "1920x1200x24"};
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = ::posix_spawn(&pid, xvfb.c_str(), &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) fail("cannot run " + xvfb.string() + ": " + std::strerror(rc));
  d->pid_ = pid;
  running_server.store(pid);
  ::close(write_end.fd);  // the child holds its copy; EOF here means it exited
  write_end.fd = -1;

  std::string number;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (number.empty() || number.back() != '\n') {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0)
      fail(xvfb.string() + " did not accept clients within " + std::to_string(timeout.count()) + " ms" + last_line(log));
    pollfd p{read_end.fd, POLLIN, 0};
    const int n = ::poll(&p, 1, static_cast<int>(left.count()));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) continue;
    char buf[32];
    const ssize_t got = ::read(read_end.fd, buf, sizeof buf);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) {  // it exited before it was ready
      int status = 0;
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      d->pid_ = -1;
      running_server.store(-1);
      fail(exit_text(status) + " before it accepted clients" + last_line(log));
    }
    number.append(buf, static_cast<std::size_t>(got));
    if (number.size() > 16) fail("Xvfb wrote '" + number + "' instead of a display number");
  }
  number.pop_back();
  if (number.empty() || !std::all_of(number.begin(), number.end(), [](char c) { return c >= '0' && c <= '9'; }))
    fail("Xvfb wrote '" + number + "' instead of a display number");
  std::string why;
  d->connection_ = hold_connection(number, secret, why);
  if (d->connection_ < 0) fail("Xvfb on :" + number + ": " + why);
  d->name_ = ":" + number;
  d->xvfb_ = xvfb;
  d->old_display_ = env("DISPLAY");
  d->old_xauthority_ = env("XAUTHORITY");
  ::setenv("DISPLAY", d->name_.c_str(), 1);
  ::setenv("XAUTHORITY", cookie.c_str(), 1);
  return d;
}

VirtualDisplay::~VirtualDisplay() {
  if (!name_.empty()) {
    restore_env("DISPLAY", old_display_);
    restore_env("XAUTHORITY", old_xauthority_);
  }
  if (connection_ >= 0) ::close(connection_);  // with -terminate, the server now exits by itself
  if (pid_ > 0) {
    running_server.store(-1);
    stop_and_reap(pid_);
  }
  std::error_code ec;
  if (!dir_.empty()) std::filesystem::remove_all(dir_, ec);
}

void kill_virtual_display_for_exit() noexcept {
  const pid_t pid = running_server.load();
  if (pid > 0) ::kill(pid, SIGKILL);
}

}  // namespace kinelab::host
