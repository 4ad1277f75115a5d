// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Scaling benchmark: the whole pipeline (read, contract,
// surgery, refine, write) of our skeletonization and of CGAL's Mean_curvature_flow_skeletonization
// (defaults) on a series of Loop-subdivided meshes, each run in its own child process so that the
// peak memory (getrusage's ru_maxrss, read by the parent through wait4) belongs to that run alone.
//
// The series: CGAL's elephant (2775 vertices) at Loop levels 0-4 (11k, 44k, 178k, 711k), armadillo
// (26k) at levels 0-3 (104k, 416k, 1.66M) and man (17k) at level 3 (1.12M). The subdivided meshes
// are written once to a cache folder (in the build folder, never in git) and reused. Only the meshes
// with at most --max-vertices vertices are used (default 110000: up to 104k; --full: 1200000).
//
// Usage:
//   mcs_scaling_benchmark --mesh-dir DIR --cache DIR [--full] [--max-vertices N] [--methods ours,mcf]
//                         [--time-limit S] [--csv FILE] [--default-allocator]
//       generates what is missing, runs every mesh and method, prints a Markdown table on stdout.
//       Every run (both methods) calls CGAL::rerun_with_transparent_huge_pages() and
//       CGAL::keep_freed_memory_for_reuse() first, as our command-line tool does;
//       --default-allocator leaves glibc's defaults, to measure the gain.
//   mcs_scaling_benchmark --run ours|mcf MESH OUTPUT_PREFIX
//       one run (what the children do): prints "RESULT key=value ..." on stdout and writes
//       OUTPUT_PREFIX.polylines.txt (one "2 x y z x y z" line per skeleton edge) and
//       OUTPUT_PREFIX.correspondence.txt (per node: its input vertex indices).
// The skeletonization class is used with its default solver traits, so a new default solver is
// measured by rebuilding and rerunning, with no change here.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Mesh_contraction_skeletonization.h>
#include <CGAL/Mean_curvature_flow_skeletonization.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/boost/graph/IO/OFF.h>

#include "mcs/memory_reuse.h"
#include "mcs/read_triangle_mesh.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::Mesh_contraction_skeletonization<Mesh> Mcs;
typedef CGAL::Mean_curvature_flow_skeletonization<Mesh> Mcf;

class Stopwatch
{
public:
  // Seconds since the previous call (or since construction).
  double lap()
  {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return s;
  }

private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

// Polylines (the format of CGAL's skeleton examples) and the node -> input vertices correspondence.
template <class Skeleton>
bool write_skeleton(const Skeleton& skeleton, const std::string& prefix)
{
  std::ofstream polylines(prefix + ".polylines.txt");
  polylines << std::setprecision(17);
  for(auto e : CGAL::make_range(edges(skeleton)))
    polylines << "2 " << skeleton[source(e, skeleton)].point << ' ' << skeleton[target(e, skeleton)].point << '\n';
  std::ofstream correspondence(prefix + ".correspondence.txt");
  for(auto v : CGAL::make_range(vertices(skeleton)))
  {
    correspondence << v;
    for(auto mv : skeleton[v].vertices)
      correspondence << ' ' << mv.idx();
    correspondence << '\n';
  }
  return bool(polylines) && bool(correspondence);
}

// === One run (child process).
int run_one(const std::string& method, const std::string& path, const std::string& prefix)
{
  Stopwatch clock;
  std::map<std::string, std::string> out;
  Mesh mesh;
  // Each method reads the way its users would: ours through the package's checked reader and
  // repair (what the command-line tool does), MCF through CGAL's reader.
  try
  {
    if(method == "ours")
    {
      CGAL::Triangle_mesh_repair_report report;
      CGAL::read_and_repair_triangle_mesh(path, mesh, report);
    }
    else if(!CGAL::IO::read_polygon_mesh(path, mesh))
      mesh.clear();
  }
  catch(const std::exception& e)
  {
    std::cerr << e.what() << std::endl;
    mesh.clear();
  }
  if(is_empty(mesh))
  {
    std::cerr << "cannot read " << path << std::endl;
    return 1;
  }
  out["read"] = std::to_string(clock.lap());
  out["vertices"] = std::to_string(num_vertices(mesh));
  try
  {
    if(method == "ours")
    {
      // Validation and canonical ordering happen in the constructor: counted as contraction.
      Mcs skeletonization(mesh);
      skeletonization.contract_until_convergence();
      out["contraction"] = std::to_string(clock.lap());
      out["iterations"] = std::to_string(skeletonization.iterations());
      out["converged"] = skeletonization.is_converged() ? "1" : "0";
      Mcs::Skeleton skeleton;
      skeletonization.connectivity_surgery(skeleton);
      out["surgery"] = std::to_string(clock.lap());
      skeletonization.refine_embedding(skeleton);
      out["refinement"] = std::to_string(clock.lap());
      if(!write_skeleton(skeleton, prefix))
        throw std::runtime_error("cannot write " + prefix + ".*");
      out["write"] = std::to_string(clock.lap());
      out["nodes"] = std::to_string(num_vertices(skeleton));
    }
    else if(method == "mcf")
    {
      // MCF's own steps: contraction (with its local remeshing), then conversion to a skeleton
      // (collapse and its own centring); there is no separate refinement.
      Mcf skeletonization(mesh);
      skeletonization.contract_until_convergence();
      out["contraction"] = std::to_string(clock.lap());
      Mcf::Skeleton skeleton;
      skeletonization.convert_to_skeleton(skeleton);
      out["surgery"] = std::to_string(clock.lap());
      if(!write_skeleton(skeleton, prefix))
        throw std::runtime_error("cannot write " + prefix + ".*");
      out["write"] = std::to_string(clock.lap());
      out["nodes"] = std::to_string(num_vertices(skeleton));
    }
    else
    {
      std::cerr << "unknown method " << method << std::endl;
      return 2;
    }
  }
  catch(const std::exception& e)
  {
    std::cerr << method << " failed on " << path << ": " << e.what() << std::endl;
    return 1;
  }
  std::cout << "RESULT";
  for(const auto& kv : out)
    std::cout << ' ' << kv.first << '=' << kv.second;
  std::cout << std::endl;
  return 0;
}

// === The series.
struct Series_mesh
{
  std::string source; // file name in the mesh folder, without ".off"
  int level;          // Loop subdivision steps
  std::size_t vertices;
  std::string name() const { return level == 0 ? source : source + "_loop" + std::to_string(level); }
};

bool file_exists(const std::string& path)
{
  struct stat s;
  return ::stat(path.c_str(), &s) == 0;
}

// Exact sizes after Loop steps on a closed triangle mesh: every edge gains a vertex, every face
// becomes four, every edge two plus three inside each face.
std::size_t loop_vertices(std::size_t v, std::size_t e, std::size_t f, int level)
{
  for(int i = 0; i < level; ++i)
  {
    v += e;
    e = 2 * e + 3 * f;
    f *= 4;
  }
  return v;
}

// Writes cache/<source>_loop<k>.off for k = 1..level from the largest level already cached.
bool generate(const std::string& mesh_dir, const std::string& cache, const Series_mesh& m)
{
  int have = m.level;
  while(have > 0 && !file_exists(cache + "/" + Series_mesh{m.source, have, 0}.name() + ".off"))
    --have;
  if(have == m.level)
    return true;
  Mesh mesh;
  const std::string start = have == 0 ? mesh_dir + "/" + m.source + ".off" : cache + "/" + Series_mesh{m.source, have, 0}.name() + ".off";
  if(!CGAL::IO::read_polygon_mesh(start, mesh))
  {
    std::cerr << "cannot read " << start << std::endl;
    return false;
  }
  for(int level = have + 1; level <= m.level; ++level)
  {
    CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(1));
    const std::string file = cache + "/" + Series_mesh{m.source, level, 0}.name() + ".off";
    std::cerr << "writing " << file << " (" << num_vertices(mesh) << " vertices)" << std::endl;
    // Written under a temporary name first so that an interrupted run leaves no truncated mesh.
    const std::string partial = file + ".partial";
    if(!CGAL::IO::write_OFF(partial, mesh, CGAL::parameters::stream_precision(17))
       || std::rename(partial.c_str(), file.c_str()) != 0)
    {
      std::cerr << "cannot write " << file << std::endl;
      return false;
    }
  }
  return true;
}

struct Measurement
{
  bool ok = false;
  std::string failure;
  std::map<std::string, double> values;
  double peak_mib = 0.;
  double cpu_seconds = 0.; // user + system time of the run's process
};

// Runs `self --run method mesh prefix` in a child process and collects its RESULT line and its peak
// resident memory.
Measurement measure(const std::string& self, const std::string& method, const std::string& mesh,
                    const std::string& prefix, int time_limit)
{
  Measurement m;
  int fds[2];
  if(::pipe(fds) != 0)
  {
    m.failure = "pipe failed";
    return m;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  // stdout and stderr both come back: the RESULT line, or the error message of a failed run.
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  std::vector<std::string> args = {self, "--run", method, mesh, prefix};
  std::vector<char*> argv;
  for(std::string& a : args)
    argv.push_back(&a[0]);
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, self.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  if(spawned != 0)
  {
    ::close(fds[0]);
    m.failure = std::string("cannot start ") + self + ": " + std::strerror(spawned);
    return m;
  }
  const auto start = std::chrono::steady_clock::now();
  std::string output;
  char buffer[4096];
  ssize_t n;
  while((n = ::read(fds[0], buffer, sizeof buffer)) > 0)
    output.append(buffer, std::size_t(n));
  ::close(fds[0]);
  // The child closed its stdout: it is done or dying. Wait, enforcing the time limit if it hangs on.
  int status = 0;
  struct rusage usage;
  bool killed = false;
  while(::wait4(pid, &status, WNOHANG, &usage) == 0)
  {
    if(time_limit > 0 && std::chrono::steady_clock::now() - start > std::chrono::seconds(time_limit))
    {
      ::kill(pid, SIGKILL);
      killed = true;
      ::wait4(pid, &status, 0, &usage);
      break;
    }
    ::usleep(10000);
  }
  m.peak_mib = double(usage.ru_maxrss) / 1024.; // ru_maxrss is in KiB on Linux
  m.cpu_seconds = double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec)
                  + 1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  if(killed)
  {
    m.failure = "time limit (" + std::to_string(time_limit) + " s)";
    return m;
  }
  if(!WIFEXITED(status) || WEXITSTATUS(status) != 0)
  {
    m.failure = WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                                    : "exit status " + std::to_string(WEXITSTATUS(status));
    // The child's last line says why.
    std::string last;
    std::istringstream lines(output);
    for(std::string line; std::getline(lines, line);)
      if(!line.empty())
        last = line;
    if(!last.empty())
      m.failure += ": " + last;
    return m;
  }
  const std::size_t at = output.find("RESULT");
  if(at == std::string::npos)
  {
    m.failure = "no RESULT line";
    return m;
  }
  std::istringstream line(output.substr(at + 6));
  std::string kv;
  while(line >> kv)
  {
    const std::size_t eq = kv.find('=');
    if(eq != std::string::npos)
      m.values[kv.substr(0, eq)] = std::atof(kv.c_str() + eq + 1);
  }
  m.ok = true;
  return m;
}

std::string fixed(double v, int digits)
{
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

double total_seconds(const Measurement& m)
{
  double t = 0.;
  for(const char* step : {"read", "contraction", "surgery", "refinement", "write"})
    if(m.values.count(step))
      t += m.values.at(step);
  return t;
}

int usage(const char* program)
{
  std::cerr << "usage: " << program
            << " --mesh-dir DIR --cache DIR [--full] [--max-vertices N] [--methods ours,mcf] [--time-limit S] [--csv FILE]\n"
            << "       [--default-allocator]\n"
            << "       " << program << " --run ours|mcf MESH OUTPUT_PREFIX\n";
  return 2;
}

} // namespace

int main(int argc, char** argv)
{
  if(argc >= 2 && std::string(argv[1]) == "--run")
  {
    if(argc != 5)
      return usage(argv[0]);
    // Both methods run with the allocator setting of our command-line tool, unless the parent was
    // given --default-allocator (which measures what the setting gains).
    const char* allocator = std::getenv("MCS_BENCHMARK_ALLOCATOR");
    if(!(allocator && std::string(allocator) == "default"))
    {
      CGAL::rerun_with_transparent_huge_pages(argv);
      CGAL::keep_freed_memory_for_reuse();
    }
    return run_one(argv[2], argv[3], argv[4]);
  }

  std::string mesh_dir, cache, csv, methods = "ours,mcf";
  std::size_t max_vertices = 110000;
  int time_limit = 0;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if(a == "--mesh-dir" && has_value) mesh_dir = argv[++i];
    else if(a == "--cache" && has_value) cache = argv[++i];
    else if(a == "--full") max_vertices = 1200000;
    else if(a == "--max-vertices" && has_value) max_vertices = std::stoul(argv[++i]);
    else if(a == "--methods" && has_value) methods = argv[++i];
    else if(a == "--time-limit" && has_value) time_limit = std::stoi(argv[++i]);
    else if(a == "--csv" && has_value) csv = argv[++i];
    else if(a == "--default-allocator") ::setenv("MCS_BENCHMARK_ALLOCATOR", "default", 1);
    else return usage(argv[0]);
  }
  if(mesh_dir.empty() || cache.empty())
    return usage(argv[0]);
  std::vector<std::string> method_list;
  {
    std::istringstream s(methods);
    std::string m;
    while(std::getline(s, m, ','))
      if(m == "ours" || m == "mcf")
        method_list.push_back(m);
      else
        return usage(argv[0]);
  }
  ::mkdir(cache.c_str(), 0755);
  const std::string output_dir = cache + "/output";
  ::mkdir(output_dir.c_str(), 0755);
  // The children are this very program.
  char self[4096];
  const ssize_t length = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if(length <= 0)
  {
    std::cerr << "cannot find this program's path" << std::endl;
    return 1;
  }
  self[length] = '\0';

  // Sizes from the source meshes, so that nothing too large is ever generated.
  std::vector<Series_mesh> series;
  const std::vector<std::pair<std::string, std::vector<int> > > plan = {
    {"elephant", {0, 1, 2, 3, 4}}, {"armadillo", {0, 1, 2, 3}}, {"man", {3}}};
  for(const auto& p : plan)
  {
    Mesh source;
    if(!CGAL::IO::read_polygon_mesh(mesh_dir + "/" + p.first + ".off", source))
    {
      std::cerr << "cannot read " << mesh_dir << "/" << p.first << ".off" << std::endl;
      return 1;
    }
    for(int level : p.second)
    {
      const std::size_t n = loop_vertices(num_vertices(source), num_edges(source), num_faces(source), level);
      if(n <= max_vertices)
        series.push_back(Series_mesh{p.first, level, n});
    }
  }
  std::sort(series.begin(), series.end(), [](const Series_mesh& a, const Series_mesh& b) { return a.vertices < b.vertices; });

  std::ofstream csv_out;
  if(!csv.empty())
  {
    csv_out.open(csv);
    csv_out << "mesh,vertices,method,ok,read,contraction,surgery,refinement,write,total,cpu,peak_mib,iterations,nodes\n";
  }
  std::cout << "Series: the meshes with at most " << max_vertices << " vertices.\n\n";
  std::cout << "| mesh | vertices | method | read (s) | contraction (s) | surgery (s) | refinement (s) | write (s) "
               "| total (s) | CPU (s) | total / vertex (us) | contraction / vertex / iteration (us) | peak memory (MiB) "
               "| iterations | nodes | MCF time / ours | ours memory / MCF |\n"
            << "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  int failures = 0;
  for(const Series_mesh& m : series)
  {
    if(!generate(mesh_dir, cache, m))
      return 1;
    const std::string file = m.level == 0 ? mesh_dir + "/" + m.source + ".off" : cache + "/" + m.name() + ".off";
    std::map<std::string, Measurement> results;
    for(const std::string& method : method_list)
    {
      std::cerr << m.name() << " (" << m.vertices << " vertices): " << method << std::endl;
      results[method] = measure(self, method, file, output_dir + "/" + m.name() + "." + method, time_limit);
    }
    for(const std::string& method : method_list)
    {
      const Measurement& r = results[method];
      const std::string label = method == "ours" ? "ours" : "MCF";
      std::cout << "| " << m.name() << " | " << m.vertices << " | " << label << " | ";
      if(!r.ok)
      {
        ++failures;
        std::cout << "failed: " << r.failure << " | | | | | | " << fixed(r.cpu_seconds, 2) << " | | | " << fixed(r.peak_mib, 0)
                  << " | | | | |\n";
        if(csv_out)
          csv_out << m.name() << ',' << m.vertices << ',' << method << ",0,,,,,,," << r.cpu_seconds << ','
                  << r.peak_mib << ",,\n";
        continue;
      }
      const auto value = [&](const char* key, int digits) {
        return r.values.count(key) ? fixed(r.values.at(key), digits) : std::string("-");
      };
      const double total = total_seconds(r);
      const double n = double(m.vertices);
      const double iterations = r.values.count("iterations") ? r.values.at("iterations") : 0.;
      std::cout << value("read", 2) << " | " << value("contraction", 2) << " | " << value("surgery", 2) << " | "
                << value("refinement", 2) << " | " << value("write", 2) << " | " << fixed(total, 2) << " | "
                << fixed(r.cpu_seconds, 2) << " | "
                << fixed(1e6 * total / n, 1) << " | "
                << (iterations > 0 ? fixed(1e6 * r.values.at("contraction") / n / iterations, 2) : std::string("-"))
                << " | " << fixed(r.peak_mib, 0) << " | "
                << (iterations > 0 ? fixed(iterations, 0) + (r.values.count("converged") && r.values.at("converged") == 0.
                                                               ? " (not converged)" : "")
                                   : std::string("-"))
                << " | " << value("nodes", 0) << " | ";
      const auto mcf = results.find("mcf");
      if(method == "ours" && mcf != results.end() && mcf->second.ok && total > 0.)
        std::cout << fixed(total_seconds(mcf->second) / total, 2) << " | "
                  << fixed(r.peak_mib / mcf->second.peak_mib, 2) << " |\n";
      else
        std::cout << "- | - |\n";
      std::cout << std::flush;
      if(csv_out)
        csv_out << m.name() << ',' << m.vertices << ',' << method << ",1," << value("read", 4) << ','
                << value("contraction", 4) << ',' << value("surgery", 4) << ',' << value("refinement", 4) << ','
                << value("write", 4) << ',' << fixed(total, 4) << ',' << fixed(r.cpu_seconds, 4) << ',' << fixed(r.peak_mib, 1) << ','
                << value("iterations", 0) << ',' << value("nodes", 0) << '\n';
    }
  }
  std::cout << "\nTimes are wall-clock seconds; CPU = user + system time of the run's process (less sensitive to "
               "other load on the machine). MCF time / ours > 1: ours is faster. Peak memory: ru_maxrss of the run's own process. "
               "Each run: read the OFF file, skeletonize, write the skeleton (polylines) and the correspondence.\n";
  return failures == 0 ? 0 : 1;
}
