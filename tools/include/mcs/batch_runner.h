// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Batch mode of the command-line tool (`skeletonize --batch DIR_OR_LIST --out-dir OUT`): many inputs
// on one machine. Every input runs in a worker process of its own, the tool itself run on that one
// input, so that a crash, a hang or a runaway allocation of one input cannot take the batch with it,
// and so that a worker's result is exactly what a single run gives. This file only finds the inputs,
// runs the workers (at most N at a time, each with an optional time limit), and keeps
// OUT/summary.csv; it knows nothing of meshes and needs no CGAL.

#ifndef MCS_TOOLS_BATCH_RUNNER_H
#define MCS_TOOLS_BATCH_RUNNER_H

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace mcs_tool {

// A mistake on the batch's command line (exit status 2), found before any worker starts. Its own
// type, not the pipeline's Usage_error, so that this header needs no CGAL.
struct Batch_usage_error
{
  std::string message;
};

// An output a worker can write: the format's name in --formats, the tool's option, the extension
// of its file in OUT (distinct suffixes, so that the outputs of one input never collide).
struct Batch_format
{
  const char* name;
  const char* option;
  const char* extension;
};

inline const std::vector<Batch_format>& batch_formats()
{
  static const std::vector<Batch_format> formats = {
    {"json", "--json", ".json"},          {"obj", "--obj", ".obj"},
    {"polylines", "--polylines", ".polylines.txt"}, {"correspondence", "--correspondence", ".csv"},
    {"contracted", "--contracted", ".contracted.off"}, {"svg", "--svg", ".svg"},
    {"closed-mesh", "--closed-mesh", ".closed.off"}, {"swc", "--swc", ".swc"},
    {"bvh", "--bvh", ".bvh"},             {"gltf", "--gltf", ".glb"}};
  return formats;
}

struct Batch_options
{
  bool enabled = false;
  std::string source;  // --batch: a folder or a list file
  std::string out_dir; // --out-dir
  std::size_t jobs = 1;
  double timeout = 0.; // seconds; 0: no limit
  std::vector<std::string> formats{"json"};
  bool quiet = false;
  // the batch command line minus the batch options: what every worker gets after its input
  std::vector<std::string> forwarded;
};

// --formats: a comma-separated list of names of batch_formats(), in their order, without repeats.
inline std::vector<std::string> parse_batch_formats(const std::string& value)
{
  std::set<std::string> asked;
  std::string known;
  for(const Batch_format& f : batch_formats())
    known += (known.empty() ? "" : ", ") + std::string(f.name);
  std::stringstream list(value);
  std::string name;
  while(std::getline(list, name, ','))
  {
    bool found = false;
    for(const Batch_format& f : batch_formats())
      found = found || name == f.name;
    if(!found)
      throw Batch_usage_error{"--formats needs a comma-separated list of " + known + "; got '" + value + "'"};
    asked.insert(name);
  }
  if(asked.empty())
    throw Batch_usage_error{"--formats needs a comma-separated list of " + known + "; got '" + value + "'"};
  std::vector<std::string> formats;
  for(const Batch_format& f : batch_formats())
    if(asked.count(f.name))
      formats.push_back(f.name);
  return formats;
}

inline const Batch_format& batch_format(const std::string& name)
{
  for(const Batch_format& f : batch_formats())
    if(name == f.name)
      return f;
  throw Batch_usage_error{"unknown format '" + name + "'"};
}

// The program the workers run: this very executable (not whatever `skeletonize` is first on the
// PATH), through /proc/self/exe where there is one.
inline std::string worker_program(const char* argv0)
{
  if(::access("/proc/self/exe", X_OK) == 0)
    return "/proc/self/exe";
  return argv0 != nullptr ? argv0 : "skeletonize";
}

namespace batch_internal {

namespace fs = std::filesystem;

struct Input
{
  std::string path; // as found in the folder or resolved from the list; the summary's "file"
  std::string name; // the outputs' path in OUT without extension (generic separators)
};

inline std::string lower(std::string s)
{
  for(char& c : s)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

inline bool readable_extension(const fs::path& p)
{
  const std::string e = lower(p.extension().string());
  return e == ".off" || e == ".obj" || e == ".ply" || e == ".stl" || e == ".xyz";
}

inline std::string trim(const std::string& s)
{
  const std::size_t b = s.find_first_not_of(" \t\r\n");
  if(b == std::string::npos)
    return std::string();
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

// Every regular file below `folder` with a readable extension, sorted by path. OUT is skipped where
// it lies inside the folder: a rerun must not take the previous run's .contracted.off for inputs.
inline std::vector<Input> inputs_of_folder(const std::string& folder, const std::string& out_dir)
{
  std::vector<std::pair<std::string, Input> > found; // sorted by the path below the folder
  std::error_code ec;
  const fs::directory_options o = fs::directory_options::skip_permission_denied;
  fs::recursive_directory_iterator it(folder, o, ec), end;
  if(ec)
    throw Batch_usage_error{"--batch " + folder + ": cannot read the folder (" + ec.message() + ")"};
  for(; it != end; it.increment(ec))
  {
    if(ec)
      throw Batch_usage_error{"--batch " + folder + ": cannot read the folder (" + ec.message() + ")"};
    std::error_code e2;
    if(it->is_directory(e2))
    {
      if(fs::exists(out_dir, e2) && fs::equivalent(it->path(), out_dir, e2))
        it.disable_recursion_pending();
      continue;
    }
    if(!it->is_regular_file(e2) || !readable_extension(it->path()))
      continue;
    const fs::path relative = it->path().lexically_relative(folder);
    Input input{it->path().string(), fs::path(relative).replace_extension().generic_string()};
    found.emplace_back(relative.generic_string(), input);
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Input> inputs;
  for(auto& f : found)
    inputs.push_back(f.second);
  return inputs;
}

// One path a line, relative to the list's folder; blank lines and '#' comments left out. The files
// are not opened here: a missing one is that input's error, not the batch's.
inline std::vector<Input> inputs_of_list(const std::string& list)
{
  std::ifstream in(list);
  if(!in)
    throw Batch_usage_error{"--batch " + list + ": cannot read the list (" + std::strerror(errno) + ")"};
  const fs::path folder = fs::path(list).parent_path();
  std::vector<Input> inputs;
  std::string line;
  while(std::getline(in, line))
  {
    line = trim(line);
    if(line.empty() || line[0] == '#')
      continue;
    const fs::path p(line);
    const fs::path path = p.is_absolute() || folder.empty() ? p : folder / p;
    inputs.push_back({path.string(), p.stem().string()});
  }
  return inputs;
}

inline std::string output_path(const std::string& out_dir, const Input& input, const Batch_format& f)
{
  return (fs::path(out_dir) / (input.name + f.extension)).string();
}

// === summary.csv (RFC 4180: a field with a comma, a quote or a line break is quoted, its quotes
// doubled)
const char* const summary_header = "file,status,seconds,nodes,error";

inline std::string csv_field(const std::string& s)
{
  if(s.find_first_of(",\"\r\n") == std::string::npos && (s.empty() || (s.front() != ' ' && s.back() != ' ')))
    return s;
  std::string out = "\"";
  for(char c : s)
    out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

inline std::vector<std::vector<std::string> > parse_csv(const std::string& text)
{
  std::vector<std::vector<std::string> > rows;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false, any = false;
  for(std::size_t i = 0; i < text.size(); ++i)
  {
    const char c = text[i];
    if(quoted)
    {
      if(c == '"' && i + 1 < text.size() && text[i + 1] == '"')
        field += '"', ++i;
      else if(c == '"')
        quoted = false;
      else
        field += c;
    }
    else if(c == '"')
      quoted = any = true;
    else if(c == ',')
      row.push_back(field), field.clear(), any = true;
    else if(c == '\n' || c == '\r')
    {
      if(c == '\r' && i + 1 < text.size() && text[i + 1] == '\n')
        ++i;
      if(any || !field.empty())
        row.push_back(field), rows.push_back(row);
      row.clear(), field.clear(), any = false;
    }
    else
      field += c, any = true;
  }
  if(any || !field.empty())
    row.push_back(field), rows.push_back(row);
  return rows;
}

struct Row
{
  std::string file, status, seconds, nodes, error;
};

// The rows of a previous summary by file; a missing or foreign file gives none.
inline std::map<std::string, Row> read_summary(const std::string& path)
{
  std::map<std::string, Row> rows;
  std::ifstream in(path, std::ios::binary);
  if(!in)
    return rows;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto table = parse_csv(text);
  if(table.empty() || table[0] != std::vector<std::string>{"file", "status", "seconds", "nodes", "error"})
    return rows;
  for(std::size_t i = 1; i < table.size(); ++i)
    if(table[i].size() == 5)
      rows[table[i][0]] = Row{table[i][0], table[i][1], table[i][2], table[i][3], table[i][4]};
  return rows;
}

// The number of elements of skeleton.nodes in the worker's JSON, or "" where it cannot be read.
// A scan of the JSON's structure (strings, with their escapes, skipped; keys remembered per level),
// not of its layout: it does not depend on how the tool breaks its lines.
inline std::string count_skeleton_nodes(const std::string& json_path)
{
  std::ifstream in(json_path, std::ios::binary);
  if(!in)
    return std::string();
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  struct Level
  {
    char type;
    std::string key; // the key of the value being read in an object
  };
  std::vector<Level> stack;
  std::string last_string;
  std::size_t target_depth = 0, count = 0; // target_depth: the nodes array's stack size once entered
  bool in_target_element = false;
  for(std::size_t i = 0; i < text.size(); ++i)
  {
    const char c = text[i];
    if(target_depth != 0 && stack.size() == target_depth && !in_target_element && c != ']' && c != ','
       && !std::isspace(static_cast<unsigned char>(c)))
      in_target_element = true, ++count; // an element of the nodes array starts
    if(c == '"')
    {
      std::string s;
      for(++i; i < text.size() && text[i] != '"'; ++i)
      {
        if(text[i] == '\\')
          ++i;
        if(i < text.size())
          s += text[i];
      }
      last_string = s;
    }
    else if(c == ':' && !stack.empty() && stack.back().type == '{')
      stack.back().key = last_string;
    else if(c == '{' || c == '[')
    {
      stack.push_back({c, std::string()});
      if(c == '[' && target_depth == 0 && stack.size() == 3 && stack[0].type == '{' && stack[0].key == "skeleton"
         && stack[1].type == '{' && stack[1].key == "nodes")
        target_depth = stack.size();
    }
    else if(c == '}' || c == ']')
    {
      if(stack.empty())
        return std::string();
      if(target_depth != 0 && stack.size() == target_depth)
        return std::to_string(count);
      stack.pop_back();
    }
    else if(c == ',' && target_depth != 0 && stack.size() == target_depth)
      in_target_element = false;
  }
  return std::string();
}

inline std::string signal_name(int sig)
{
  static const std::map<int, const char*> names = {
    {SIGSEGV, "SIGSEGV"}, {SIGABRT, "SIGABRT"}, {SIGBUS, "SIGBUS"},   {SIGFPE, "SIGFPE"},   {SIGILL, "SIGILL"},
    {SIGKILL, "SIGKILL"}, {SIGTERM, "SIGTERM"}, {SIGINT, "SIGINT"},   {SIGHUP, "SIGHUP"},   {SIGPIPE, "SIGPIPE"},
    {SIGTRAP, "SIGTRAP"}, {SIGXCPU, "SIGXCPU"}, {SIGXFSZ, "SIGXFSZ"}, {SIGSYS, "SIGSYS"},   {SIGQUIT, "SIGQUIT"},
    {SIGUSR1, "SIGUSR1"}, {SIGUSR2, "SIGUSR2"}, {SIGALRM, "SIGALRM"}};
  const auto n = names.find(sig);
  return n != names.end() ? n->second : "SIG" + std::to_string(sig);
}

inline std::string short_number(double x)
{
  std::ostringstream s;
  s << x;
  return s.str();
}

// The last line of a worker's stderr that is not blank.
inline std::string last_line(const std::string& text)
{
  std::size_t end = text.size();
  while(end > 0)
  {
    const std::size_t start = text.find_last_of('\n', end - 1);
    const std::size_t b = start == std::string::npos ? 0 : start + 1;
    const std::string line = trim(text.substr(b, end - b));
    if(!line.empty())
      return line;
    if(start == std::string::npos)
      break;
    end = start;
  }
  return std::string();
}

// The workers running now, for the signal handler: an interrupted batch takes its workers with it
// instead of leaving them to finish unseen.
constexpr std::size_t max_jobs = 1024;
inline volatile std::sig_atomic_t running_workers[max_jobs] = {};
inline void (*previous_handlers[NSIG])(int) = {}; // SIG_DFL is a null pointer too
inline bool handler_installed[NSIG] = {};

inline void on_batch_signal(int sig)
{
  for(std::size_t i = 0; i < max_jobs; ++i)
    if(running_workers[i] > 0)
      ::kill(static_cast<pid_t>(running_workers[i]), sig);
  // then what the tool does on this signal (remove a half-written summary, die of the signal)
  std::signal(sig, previous_handlers[sig]);
  std::raise(sig);
}

// The batch's progress on stderr: on a terminal one status line that rewrites itself, else one
// line per finished input (a log keeps them); nothing with --quiet.
class Batch_progress
{
public:
  Batch_progress(std::string program, bool quiet, std::size_t total)
    : program_(std::move(program)), quiet_(quiet), terminal_(::isatty(STDERR_FILENO) == 1), total_(total)
  {}

  void update(std::size_t done, std::size_t failed, std::size_t running)
  {
    if(quiet_ || !terminal_ || (shown_ && done == done_ && failed == failed_ && running == running_))
      return;
    done_ = done, failed_ = failed, running_ = running;
    std::cerr << "\r\033[K" << program_ << ": batch " << done << " of " << total_ << " done, " << failed << " failed, "
              << running << " running" << std::flush;
    shown_ = true;
  }

  void finished(std::size_t done, const Row& row, bool skipped)
  {
    if(quiet_ || terminal_)
      return;
    std::cerr << program_ << ": batch " << done << " of " << total_ << ": " << row.file << ": ";
    if(skipped)
      std::cerr << "skipped, its outputs exist";
    else
      std::cerr << row.status << (row.seconds.empty() ? "" : ", " + row.seconds + " s")
                << (row.nodes.empty() ? "" : ", " + row.nodes + " nodes")
                << (row.error.empty() ? "" : ": " + row.error);
    std::cerr << "\n";
  }

  void message(const std::string& line)
  {
    if(quiet_)
      return;
    clear();
    std::cerr << program_ << ": " << line << "\n";
  }

  void clear()
  {
    if(shown_)
      std::cerr << "\r\033[K" << std::flush;
    shown_ = false;
  }

private:
  std::string program_;
  bool quiet_, terminal_;
  std::size_t total_;
  bool shown_ = false;
  std::size_t done_ = 0, failed_ = 0, running_ = 0; // what the status line shows
};

struct Worker
{
  std::size_t input;
  pid_t pid;
  int stderr_fd; // the read end of the worker's stderr; -1 once it is at its end
  std::string stderr_text;
  std::chrono::steady_clock::time_point start;
  bool killed = false; // by the time limit
};

// Appends what the worker wrote on stderr since the last call; keeps the last 64 KiB, where its
// last line is.
inline void read_stderr(Worker& w)
{
  char buffer[4096];
  while(w.stderr_fd >= 0)
  {
    const ssize_t n = ::read(w.stderr_fd, buffer, sizeof(buffer));
    if(n > 0)
    {
      w.stderr_text.append(buffer, static_cast<std::size_t>(n));
      if(w.stderr_text.size() > 65536)
        w.stderr_text.erase(0, w.stderr_text.size() - 65536);
      continue;
    }
    if(n < 0 && errno == EINTR)
      continue;
    if(n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK))
      return;
    ::close(w.stderr_fd); // end of file, or an error: nothing more will come
    w.stderr_fd = -1;
  }
}

// Starts `program` on `arguments` (without argv[0]) with stdin and stdout on /dev/null and stderr
// into a pipe. Returns the error number of a failed start (the worker is then not running), else 0.
inline int spawn_worker(const std::string& program, const std::vector<std::string>& arguments, Worker& w)
{
  int fds[2];
  if(::pipe2(fds, O_CLOEXEC) != 0) // close-on-exec: a worker must not hold another one's pipe
    return errno;
  posix_spawn_file_actions_t actions;
  ::posix_spawn_file_actions_init(&actions);
  ::posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  ::posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  ::posix_spawn_file_actions_adddup2(&actions, fds[1], STDERR_FILENO);
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for(const std::string& a : arguments)
    argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const bool on_path = program.find('/') == std::string::npos;
  const int error = on_path ? ::posix_spawnp(&w.pid, program.c_str(), &actions, nullptr, argv.data(), environ)
                            : ::posix_spawn(&w.pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  ::posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  if(error != 0)
  {
    ::close(fds[0]);
    return error;
  }
  ::fcntl(fds[0], F_SETFL, ::fcntl(fds[0], F_GETFL) | O_NONBLOCK);
  w.stderr_fd = fds[0];
  w.start = std::chrono::steady_clock::now();
  return 0;
}

} // namespace batch_internal

// Writes a file atomically: the tool's write_atomically().
typedef std::function<bool(const std::string&, const std::function<void(std::ostream&)>&, std::string&)> Batch_writer;

// Runs the batch; returns the exit status: 0 every input ok, 3 some input not ok, 1 the summary
// could not be written. Throws Batch_usage_error before any worker starts (no inputs, two inputs with one
// output name, OUT not creatable).
inline int run_batch(const Batch_options& options, const std::string& program_name, const std::string& worker,
                     const Batch_writer& write_file)
{
  namespace fs = std::filesystem;
  using namespace batch_internal;
  const std::string& out_dir = options.out_dir;
  std::error_code ec;

  // --- The inputs and their outputs; every conflict is found before anything runs.
  if(!fs::exists(options.source, ec))
    throw Batch_usage_error{"--batch " + options.source + ": no such file or folder"};
  const bool folder = fs::is_directory(options.source, ec);
  const std::vector<Input> inputs = folder ? inputs_of_folder(options.source, out_dir) : inputs_of_list(options.source);
  if(inputs.empty())
    throw Batch_usage_error{"--batch " + options.source + ": " + (folder ? "no file with the extension .off, .obj, .ply, .stl or .xyz in the folder"
                                                                  : "the list names no file")};
  std::vector<const Batch_format*> formats;
  for(const std::string& name : options.formats)
    formats.push_back(&batch_format(name));
  const std::string summary_path = (fs::path(out_dir) / "summary.csv").string();
  std::map<std::string, std::string> writer_of; // output path -> the input that writes it
  writer_of[fs::path(summary_path).lexically_normal().string()] = "";
  for(const Input& input : inputs)
    for(const Batch_format* f : formats)
    {
      const std::string path = output_path(out_dir, input, *f);
      const auto taken = writer_of.emplace(fs::path(path).lexically_normal().string(), input.path);
      if(taken.second)
        continue;
      if(taken.first->second.empty())
        throw Batch_usage_error{"--batch: " + input.path + " would write " + path + ", the batch's own summary"};
      if(taken.first->second == input.path)
        throw Batch_usage_error{"--batch: " + input.path + " is listed twice"};
      throw Batch_usage_error{"--batch: " + taken.first->second + " and " + input.path + " would both write " + path
                        + " (give them different names, or run them in separate batches)"};
    }

  // --- OUT: created if missing, and writable (found now, not after the first worker).
  if(fs::exists(out_dir, ec) && !fs::is_directory(out_dir, ec))
    throw Batch_usage_error{"--out-dir " + out_dir + ": is not a folder"};
  fs::create_directories(out_dir, ec);
  if(!fs::is_directory(out_dir, ec))
    throw Batch_usage_error{"--out-dir " + out_dir + ": cannot create the folder" + (ec ? " (" + ec.message() + ")" : std::string())};
  {
    const std::string probe = (fs::path(out_dir) / (".summary.csv.probe-" + std::to_string(::getpid()))).string();
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
    if(fd < 0)
      throw Batch_usage_error{"--out-dir " + out_dir + ": cannot write in the folder (" + std::strerror(errno) + ")"};
    ::close(fd);
    ::unlink(probe.c_str());
  }

  const std::map<std::string, Row> previous = read_summary(summary_path);
  const bool with_json = std::find(options.formats.begin(), options.formats.end(), "json") != options.formats.end();
  const auto json_of = [&](const Input& input) { return output_path(out_dir, input, batch_format("json")); };

  std::vector<Row> rows(inputs.size());
  std::vector<bool> finished(inputs.size(), false);
  std::size_t done = 0, failed = 0, skipped = 0;
  Batch_progress progress(program_name, options.quiet, inputs.size());
  bool summary_written = true;
  const auto write_summary = [&]() {
    std::string error;
    summary_written = write_file(summary_path, [&](std::ostream& out) {
      out << summary_header << "\n";
      for(std::size_t i = 0; i < inputs.size(); ++i)
        if(finished[i])
          out << csv_field(rows[i].file) << ',' << rows[i].status << ',' << rows[i].seconds << ',' << rows[i].nodes << ','
              << csv_field(rows[i].error) << "\n";
    }, error);
    if(!summary_written)
    {
      progress.clear();
      std::cerr << program_name << ": error: " << error << "\n";
    }
  };
  const auto record = [&](std::size_t i, const Row& row, bool was_skipped) {
    rows[i] = row;
    finished[i] = true;
    ++done;
    failed += row.status != "ok";
    skipped += was_skipped;
    progress.finished(done, row, was_skipped);
  };

  // --- Inputs done before (every output there: each was renamed into place whole) are not run again.
  std::vector<std::size_t> to_run;
  for(std::size_t i = 0; i < inputs.size(); ++i)
  {
    bool all = true;
    for(const Batch_format* f : formats)
      all = all && fs::exists(output_path(out_dir, inputs[i], *f), ec);
    if(!all)
    {
      to_run.push_back(i);
      continue;
    }
    const auto p = previous.find(inputs[i].path);
    Row row = p != previous.end() && p->second.status == "ok" ? p->second : Row{inputs[i].path, "ok", "", "", ""};
    if(row.nodes.empty() && with_json)
      row.nodes = count_skeleton_nodes(json_of(inputs[i]));
    record(i, row, true);
  }

  // --- The workers.
  for(int sig : {SIGINT, SIGTERM, SIGHUP})
  {
    void (*previous_handler)(int) = std::signal(sig, on_batch_signal);
    if(previous_handler == SIG_IGN || previous_handler == SIG_ERR) // e.g. SIGHUP under nohup: stays ignored
      std::signal(sig, previous_handler == SIG_IGN ? SIG_IGN : SIG_DFL);
    else
      previous_handlers[sig] = previous_handler, handler_installed[sig] = true;
  }
  const std::size_t jobs = std::min(std::max<std::size_t>(options.jobs, 1), max_jobs);
  std::vector<Worker> running;
  std::size_t next = 0;
  const auto seconds_of = [](const Worker& w) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - w.start).count();
  };
  const auto finish = [&](Worker& w, int status) {
    const Input& input = inputs[w.input];
    Row row{input.path, "ok", "", "", ""};
    std::ostringstream seconds;
    seconds << std::fixed << std::setprecision(3) << seconds_of(w);
    row.seconds = seconds.str();
    const std::string said = last_line(w.stderr_text);
    if(w.killed && WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
      row.status = "timeout", row.error = "timed out after " + short_number(options.timeout) + " s";
    else if(WIFSIGNALED(status))
      row.status = "crashed", row.error = "killed by signal " + std::to_string(WTERMSIG(status)) + " ("
                                          + signal_name(WTERMSIG(status)) + ")" + (said.empty() ? "" : "; " + said);
    else if(WEXITSTATUS(status) != 0)
      row.status = "error", row.error = said.empty() ? "exit status " + std::to_string(WEXITSTATUS(status)) : said;
    else
      for(const Batch_format* f : formats)
        if(row.status == "ok" && !fs::exists(output_path(out_dir, input, *f), ec))
          row.status = "error", row.error = "exit status 0 but no " + output_path(out_dir, input, *f);
    if(row.status == "ok" && with_json)
      row.nodes = count_skeleton_nodes(json_of(input));
    if(row.status != "ok") // a worker killed while writing leaves its temporary file (see temporary_path())
      for(const Batch_format* f : formats)
      {
        const fs::path target(output_path(out_dir, input, *f));
        fs::remove(target.parent_path() / ("." + target.filename().string() + ".tmp-" + std::to_string(w.pid)), ec);
      }
    record(w.input, row, false);
    write_summary();
  };
  const auto update = [&]() { progress.update(done, failed, running.size()); };
  update();
  while(next < to_run.size() || !running.empty())
  {
    while(running.size() < jobs && next < to_run.size())
    {
      const std::size_t i = to_run[next++];
      const Input& input = inputs[i];
      // a path that starts with '-' would be read as an option
      std::vector<std::string> arguments{input.path[0] == '-' ? "./" + input.path : input.path, "--quiet"};
      for(const Batch_format* f : formats)
      {
        arguments.push_back(f->option);
        arguments.push_back(output_path(out_dir, input, *f));
      }
      arguments.insert(arguments.end(), options.forwarded.begin(), options.forwarded.end());
      Worker w{i, -1, -1, std::string(), std::chrono::steady_clock::now()};
      fs::create_directories(fs::path(output_path(out_dir, input, *formats[0])).parent_path(), ec);
      const int error = spawn_worker(worker, arguments, w);
      if(error != 0)
      {
        record(i, Row{input.path, "error", "", "", "cannot start the worker " + worker + ": " + std::strerror(error)}, false);
        write_summary();
        continue;
      }
      running.push_back(w);
      for(std::size_t k = 0; k < max_jobs; ++k)
        if(running_workers[k] == 0)
        {
          running_workers[k] = w.pid;
          break;
        }
    }
    update();
    if(running.empty())
      continue;

    // Wait for output, an exit or the next time limit; at most 200 ms, so that an exit is seen
    // even where a pipe's end is not.
    int wait_ms = 200;
    if(options.timeout > 0.)
      for(const Worker& w : running)
        if(!w.killed)
          wait_ms = std::min(wait_ms, std::max(0, static_cast<int>((options.timeout - seconds_of(w)) * 1000.) + 1));
    std::vector<pollfd> fds;
    for(const Worker& w : running)
      if(w.stderr_fd >= 0)
        fds.push_back({w.stderr_fd, POLLIN, 0});
      else // its stderr is at its end: it is exiting
        wait_ms = std::min(wait_ms, 2);
    if(fds.empty())
      ::usleep(static_cast<useconds_t>(wait_ms) * 1000);
    else
      ::poll(fds.data(), fds.size(), wait_ms);

    for(std::size_t k = 0; k < running.size();)
    {
      Worker& w = running[k];
      read_stderr(w);
      int status = 0;
      const pid_t reaped = ::waitpid(w.pid, &status, WNOHANG);
      if(reaped == w.pid || (reaped < 0 && errno == ECHILD))
      {
        for(std::size_t j = 0; j < max_jobs; ++j)
          if(running_workers[j] == w.pid)
            running_workers[j] = 0;
        read_stderr(w); // the rest: the worker is gone, so all it wrote is in the pipe
        if(w.stderr_fd >= 0)
          ::close(w.stderr_fd);
        finish(w, status);
        running.erase(running.begin() + static_cast<std::ptrdiff_t>(k));
        update();
        continue;
      }
      if(options.timeout > 0. && !w.killed && seconds_of(w) >= options.timeout)
      {
        ::kill(w.pid, SIGKILL);
        w.killed = true;
      }
      ++k;
    }
  }
  for(int sig : {SIGINT, SIGTERM, SIGHUP})
    if(handler_installed[sig])
      std::signal(sig, previous_handlers[sig]), handler_installed[sig] = false;

  // once more at the end: where nothing ran (every input skipped), the summary is written here
  write_summary();
  progress.clear();
  std::ostringstream line;
  line << "batch: " << inputs.size() << " inputs, " << inputs.size() - failed << " ok";
  if(skipped)
    line << " (" << skipped << " skipped: their outputs exist)";
  line << ", " << failed << " failed; summary in " << summary_path;
  progress.message(line.str());
  if(!summary_written)
    return 1;
  return failed == 0 ? 0 : 3;
}

} // namespace mcs_tool

#endif // MCS_TOOLS_BATCH_RUNNER_H
