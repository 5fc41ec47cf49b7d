#include "step_isolated.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <new>

#include "blockplan/error.hpp"
#include "module.hpp"
#include "step_module.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define BLOCKPLAN_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define BLOCKPLAN_ASAN 1
#endif
#endif

namespace blockplan::detail {
namespace {

class Writer {
 public:
  template <class T>
  void pod(const T& value) {
    out_.append(reinterpret_cast<const char*>(&value), sizeof value);
  }
  void text(const std::string& s) {
    pod(s.size());
    out_ += s;
  }
  template <class Matrix>
  void matrix(const Matrix& m) {
    pod(static_cast<std::size_t>(m.rows()));
    out_.append(reinterpret_cast<const char*>(m.data()), sizeof(typename Matrix::Scalar) * m.size());
  }
  void mesh(const TriMesh& m) {
    matrix(m.vertices);
    matrix(m.triangles);
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(const std::string& in) : in_(in) {}
  template <class T>
  T pod() {
    T value;
    std::memcpy(static_cast<void*>(&value), bytes(sizeof value), sizeof value);  // Eigen matrices too: plain doubles
    return value;
  }
  std::string text() {
    const auto n = pod<std::size_t>();
    return std::string(bytes(n), n);
  }
  template <class Matrix>
  void matrix(Matrix& m) {
    const auto rows = pod<std::size_t>();
    BP_CHECK(rows <= in_.size(), internal, "the STEP reader's answer is malformed");
    m.resize(static_cast<Eigen::Index>(rows), 3);
    std::memcpy(m.data(), bytes(sizeof(typename Matrix::Scalar) * m.size()),
                sizeof(typename Matrix::Scalar) * m.size());
  }
  TriMesh mesh() {
    TriMesh m;
    matrix(m.vertices);
    matrix(m.triangles);
    return m;
  }
  bool done() const { return at_ == in_.size(); }

 private:
  const char* bytes(std::size_t n) {
    BP_CHECK(n <= in_.size() - at_, internal, "the STEP reader's answer is truncated");
    const char* p = in_.data() + at_;
    at_ += n;
    return p;
  }
  const std::string& in_;
  std::size_t at_ = 0;
};

/// What the child says first.
enum class Answer : char { model, error, out_of_memory };

void write_all(int fd, const std::string& bytes) {
  for (std::size_t at = 0; at < bytes.size();) {
    const ssize_t n = ::write(fd, bytes.data() + at, bytes.size() - at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the parent went away: nobody to tell
    at += static_cast<std::size_t>(n);
  }
}

std::string read_all(int fd) {
  std::string out;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return out;
    out.append(buffer, static_cast<std::size_t>(n));
  }
}

std::size_t half_the_ram() {
  const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && size > 0 ? static_cast<std::size_t>(pages) * static_cast<std::size_t>(size) / 2 : 0;
}

/// The child: the limits, the reading, the answer on `fd`; never returns.
[[noreturn]] void child(int fd, const std::filesystem::path& path, StepReadOptions options) {
  // what goes wrong comes back through `fd`; a crash's own report (a sanitizer's) would only add
  // lines to the one-line error
  if (const int null = ::open("/dev/null", O_WRONLY); null >= 0) ::dup2(null, STDERR_FILENO), ::close(null);
  // and a crash ends the child as the signal does: no handler of the parent's (a sanitizer's, a
  // fuzzer's) turns it into a report or an exit code
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) std::signal(sig, SIG_DFL);
#ifndef BLOCKPLAN_ASAN
  if (options.memory_limit > 0) {
    const rlimit memory{options.memory_limit, options.memory_limit};
    setrlimit(RLIMIT_AS, &memory);
  }
#endif
  const double whole = std::floor(options.time_limit_s);
  itimerval timer{};
  timer.it_value.tv_sec = static_cast<time_t>(whole);
  timer.it_value.tv_usec = static_cast<suseconds_t>(std::lround(1e6 * (options.time_limit_s - whole)));
  if (timer.it_value.tv_sec == 0 && timer.it_value.tv_usec == 0) timer.it_value.tv_usec = 1;
  setitimer(ITIMER_REAL, &timer, nullptr);  // SIGALRM ends the child
  options.isolate = false;
  Writer w;
  try {
    const StepModel model = read_step(path, options);
    w.pod(Answer::model);
    std::string body = serialize(model);
    std::string head = w.take();
    write_all(fd, head + body);
  } catch (const Error& e) {
    w.pod(Answer::error);
    w.pod(e.category());
    w.text(e.message());
    w.text(e.part());
    write_all(fd, w.take());
  } catch (const std::bad_alloc&) {
    w.pod(Answer::out_of_memory);
    write_all(fd, w.take());
  }
  ::close(fd);
  _exit(0);  // no atexit handlers, no flushing of the parent's buffers
}

[[noreturn]] void died(int status, const StepReadOptions& options) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    BP_CHECK(sig != SIGALRM, limit,
             "OpenCASCADE took more than " << options.time_limit_s << " s reading the STEP file, and was stopped");
    BP_FAIL(input, "OpenCASCADE crashed reading the STEP file (SIG"
                       << sigabbrev_np(sig) << "): the file is damaged, or holds an entity it cannot read");
  }
  BP_FAIL(input, "the STEP reader ended without an answer (exit status " << WEXITSTATUS(status) << ")");
}

}  // namespace

std::string serialize(const StepModel& model) {
  Writer w;
  w.text(model.name);
  w.text(model.file_units);
  w.pod(model.tree.size());
  for (const StepNode& n : model.tree) {
    w.text(n.name), w.text(n.product), w.pod(n.parent), w.pod(n.part), w.text(n.skipped);
    w.pod(n.representation_item);
  }
  w.pod(model.parts.size());
  for (const StepPart& p : model.parts) {
    w.text(p.name), w.pod(p.shape);
    const Eigen::Matrix4d placement = p.placement.matrix();
    w.pod(placement), w.pod(p.rigid), w.mesh(p.mesh);
  }
  w.pod(model.shapes.size());
  for (const TriMesh& m : model.shapes) w.mesh(m);
  w.pod(model.shape_names.size());
  for (const std::string& n : model.shape_names) w.text(n);
  w.pod(model.unreadable_entities);
  w.text(model.unreadable);
  return w.take();
}

StepModel deserialize(const std::string& bytes) {
  Reader r(bytes);
  StepModel model;
  model.name = r.text();
  model.file_units = r.text();
  model.tree.resize(r.pod<std::size_t>());
  for (StepNode& n : model.tree) {
    n.name = r.text(), n.product = r.text(), n.parent = r.pod<int>(), n.part = r.pod<int>(), n.skipped = r.text();
    n.representation_item = r.pod<bool>();
  }
  model.parts.resize(r.pod<std::size_t>());
  for (StepPart& p : model.parts) {
    p.name = r.text(), p.shape = r.pod<std::size_t>();
    p.placement = Eigen::Isometry3d(r.pod<Eigen::Matrix4d>());
    p.rigid = r.pod<bool>(), p.mesh = r.mesh();
  }
  model.shapes.resize(r.pod<std::size_t>());
  for (TriMesh& m : model.shapes) m = r.mesh();
  model.shape_names.resize(r.pod<std::size_t>());
  for (std::string& n : model.shape_names) n = r.text();
  model.unreadable_entities = r.pod<std::size_t>();
  model.unreadable = r.text();
  BP_CHECK(r.done(), internal, "the STEP reader's answer has bytes left over");
  return model;
}

StepModel read_step_isolated(const std::filesystem::path& path, StepReadOptions options) {
  if (options.memory_limit == 0) options.memory_limit = half_the_ram();
  int fds[2];
  if (::pipe(fds) != 0) {  // no process to spare: read here
    options.isolate = false;
    return read_step(path, options);
  }
  // the STEP module loaded here, so that the child's memory and time limits measure OpenCASCADE's
  // reading, not the mapping of its libraries
  (void)module<StepModule>("step");
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]), ::close(fds[1]);
    options.isolate = false;
    return read_step(path, options);
  }
  if (pid == 0) {
    ::close(fds[0]);
    child(fds[1], path, options);
  }
  ::close(fds[1]);
  const std::string answer = read_all(fds[0]);
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (answer.empty() || !WIFEXITED(status) || WEXITSTATUS(status) != 0) died(status, options);
  const auto tag = static_cast<Answer>(answer.front());
  const std::string body = answer.substr(1);
  if (tag == Answer::model) return deserialize(body);
  if (tag == Answer::out_of_memory)
    BP_FAIL(limit, "reading the STEP file needs more than " << options.memory_limit / (1 << 20)
                                                            << " MiB (half the RAM); OpenCASCADE ran out of memory");
  Reader r(body);
  const auto category = r.pod<ErrorCategory>();
  const std::string message = r.text(), part = r.text();
  throw Error(category, message, "", part);
}

}  // namespace blockplan::detail
