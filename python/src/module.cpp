// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Python module's compiled part (pybind11): NumPy arrays in, the pipeline of
// mcs/skeletonize_pipeline.h (the one the command-line tool runs, so that both give the same
// skeleton and the same JSON), a result object with arrays and the tool's writers out. The Python
// package (mesh_contraction_skeletonization/__init__.py) wraps it with keyword options.

#include "mcs/progress_reporter.h"
#include "mcs/read_triangle_mesh.h"
#include "mcs/skeletonize_pipeline.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace py = pybind11;
using namespace mcs_tool;

namespace {

typedef CGAL::Mesh_contraction_skeletonization_error Error;

// Every option the pipeline takes, by the names of the JSON's "parameters" (the library's field
// names); X(name) for the library's options, the type from the field.
#define MCS_SKELETONIZATION_OPTIONS(X)                                                                 \
  X(attraction_weight) X(contraction_strength) X(initial_contraction_weight) X(contraction_weight_growth) \
  X(volume_ratio_threshold) X(max_iterations) X(proxy_vertex_count) X(proxy_adapts_to_thickness)        \
  X(contract_at_full_resolution) X(shape_weight) X(sampling_weight) X(junction_merge_ratio)             \
  X(centre_at_boundary_loops) X(split_edges_leaving_the_mesh) X(slice_long_regions) X(node_spacing)     \
  X(merge_small_terminal_nodes) X(centre_terminal_nodes) X(centre_nodes_on_medial_axis)                 \
  X(merge_branches_inside_junction_balls) X(merge_flush_branches) X(merge_round_ends)                   \
  X(collapse_round_components) X(parallel)

const char* wrap_name(CGAL::Input_wrap_mode mode)
{
  return mode == CGAL::Input_wrap_mode::ALWAYS ? "always" : mode == CGAL::Input_wrap_mode::NEVER ? "never" : "auto";
}

// The defaults, as the keywords of skeletonize() take them.
py::dict default_options()
{
  const Pipeline_options o;
  py::dict d;
#define MCS_DEFAULT(name) d[#name] = o.skeletonization.name;
  MCS_SKELETONIZATION_OPTIONS(MCS_DEFAULT)
#undef MCS_DEFAULT
  d["wrap"] = wrap_name(o.route.wrap);
  d["relative_alpha"] = o.route.relative_alpha;
  d["relative_offset"] = o.route.relative_offset;
  d["remove_outliers"] = o.route.remove_outliers;
  d["fill_holes"] = o.route.fill_holes;
  d["repair"] = o.route.repair;
  d["skip_refinement"] = o.skip_refinement;
  d["prune"] = o.prune;
  d["prune_level"] = py::none();
  d["prune_branches"] = py::none();
  d["root"] = py::none();
  d["bone_angle"] = o.bone_angle;
  return d;
}

[[noreturn]] void invalid(const std::string& message) { throw Error(Error::INVALID_PARAMETER, message); }

// A keyword's value as T: bool only from a Python bool (1 is not a flag), counts only from
// non-negative integers, numbers only finite.
template <class T>
T value_of(const std::string& name, py::handle value)
{
  if constexpr(std::is_same_v<T, bool>)
  {
    if(!py::isinstance<py::bool_>(value))
      invalid(name + " needs True or False, got " + std::string(py::str(py::repr(value))));
    return value.cast<bool>();
  }
  else if constexpr(std::is_integral_v<T>)
  {
    if(py::isinstance<py::bool_>(value) || !py::isinstance<py::int_>(value))
      invalid(name + " needs an integer, got " + std::string(py::str(py::repr(value))));
    const long long n = value.cast<long long>();
    if(n < 0)
      invalid(name + " needs an integer >= 0, got " + std::to_string(n));
    return static_cast<T>(n);
  }
  else
  {
    if(py::isinstance<py::bool_>(value) || !(py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value)))
      invalid(name + " needs a number, got " + std::string(py::str(py::repr(value))));
    const double d = value.cast<double>();
    if(!std::isfinite(d))
      invalid(name + " needs a finite number, got " + std::string(py::str(py::repr(value))));
    return d;
  }
}

// The options from skeletonize()'s keywords (names checked by the Python side); ranges are
// checked where the command line checks them, or by the library.
Pipeline_options options_of(const py::dict& keywords)
{
  Pipeline_options o;
  bool level_given = false, branches_given = false;
  for(const auto& item : keywords)
  {
    const std::string name = py::str(item.first);
    const py::handle value = item.second;
    bool known = false;
#define MCS_SET(field)                                                                      \
  if(name == #field)                                                                        \
  {                                                                                         \
    o.skeletonization.field = value_of<decltype(o.skeletonization.field)>(name, value);     \
    known = true;                                                                           \
  }
    MCS_SKELETONIZATION_OPTIONS(MCS_SET)
#undef MCS_SET
    if(known)
      continue;
    if(name == "wrap")
    {
      const std::string v = py::isinstance<py::str>(value) ? value.cast<std::string>() : std::string();
      if(v == "auto") o.route.wrap = CGAL::Input_wrap_mode::AUTOMATIC;
      else if(v == "always") o.route.wrap = CGAL::Input_wrap_mode::ALWAYS;
      else if(v == "never") o.route.wrap = CGAL::Input_wrap_mode::NEVER;
      else invalid("wrap needs 'auto', 'always' or 'never', got " + std::string(py::str(py::repr(value))));
    }
    else if(name == "relative_alpha") o.route.relative_alpha = value_of<double>(name, value);
    else if(name == "relative_offset") o.route.relative_offset = value_of<double>(name, value);
    else if(name == "remove_outliers") o.route.remove_outliers = value_of<bool>(name, value);
    else if(name == "fill_holes") o.route.fill_holes = value_of<bool>(name, value);
    else if(name == "repair") o.route.repair = value_of<bool>(name, value);
    else if(name == "skip_refinement") o.skip_refinement = value_of<bool>(name, value);
    else if(name == "prune") o.prune = o.prune || value_of<bool>(name, value);
    else if(name == "bone_angle")
    {
      o.bone_angle = value_of<double>(name, value);
      if(!(o.bone_angle >= 0. && o.bone_angle < 180.))
        invalid("bone_angle needs an angle in degrees, 0 <= A < 180, got " + std::to_string(o.bone_angle));
    }
    else if(value.is_none() && (name == "prune_level" || name == "prune_branches" || name == "root"))
      continue;
    else if(name == "prune_level")
    {
      o.pruning.volume_fraction = value_of<double>(name, value);
      if(!(o.pruning.volume_fraction >= 0. && o.pruning.volume_fraction < 1.))
        invalid("prune_level needs a fraction of the skeleton's volume, 0 <= F < 1, got "
                + std::to_string(o.pruning.volume_fraction));
      o.prune = level_given = true;
    }
    else if(name == "prune_branches")
    {
      o.pruning.max_branches = value_of<std::size_t>(name, value);
      if(o.pruning.max_branches < 1)
        invalid("prune_branches needs an integer >= 1, got 0");
      o.prune = branches_given = true;
    }
    else if(name == "root")
    {
      o.root = value_of<std::size_t>(name, value);
      o.root_given = true;
    }
    else
      throw py::type_error("skeletonize() got an unexpected keyword argument '" + name + "'");
  }
  // as on the command line: a branch count alone asks for that many branches, whatever their volume
  if(branches_given && !level_given)
    o.pruning.volume_fraction = 0.;
  o.skeletonization.check();
  return o;
}

// What skeletonize() returns: the run, kept whole so that every writer can be called on it.
struct Result
{
  std::shared_ptr<Pipeline_result> run;
  Pipeline_options options;
  std::vector<std::string> warnings, notices;
};

template <class T>
py::array_t<T> array_of(const std::vector<T>& values)
{
  py::array_t<T> a(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

py::array_t<double> points_array(const std::vector<Point>& points)
{
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), py::ssize_t(3)});
  auto m = a.mutable_unchecked<2>();
  for(std::size_t i = 0; i < points.size(); ++i)
    for(int c = 0; c < 3; ++c)
      m(static_cast<py::ssize_t>(i), c) = points[i][c];
  return a;
}

// -1 where a std::size_t says "none".
py::array_t<long long> index_array(const std::vector<std::size_t>& indices)
{
  py::array_t<long long> a(static_cast<py::ssize_t>(indices.size()));
  long long* out = a.mutable_data();
  for(std::size_t i = 0; i < indices.size(); ++i)
    out[i] = indices[i] == static_cast<std::size_t>(-1) ? -1 : static_cast<long long>(indices[i]);
  return a;
}

// The progress of a Python call: silent, but it hands a pending signal (Ctrl-C in a notebook) back
// to Python between the pipeline's steps, as an exception that unwinds the run, instead of after it.
// Python runs its signal handlers on the main thread only; elsewhere the check finds nothing.
class Interruptible_progress : public Progress_reporter
{
public:
  explicit Interruptible_progress(std::size_t max_iterations) : Progress_reporter("skeletonize", true, max_iterations) {}
  void start_step(CGAL::Mesh_contraction_step) { check(true); }
  bool contraction_iteration(std::size_t, double)
  {
    check(true);
    return true;
  }
  void surgery_progress(double) { check(false); }
  void refinement_stage(std::size_t, std::size_t, const char*) { check(true); }

private:
  // `always`: at a step or an iteration; otherwise (the surgery reports often) every 50 ms at most,
  // as taking the GIL costs.
  void check(bool always)
  {
    const auto now = std::chrono::steady_clock::now();
    if(!always && now - last_check_ < std::chrono::milliseconds(50))
      return;
    last_check_ = now;
    py::gil_scoped_acquire gil;
    if(PyErr_CheckSignals() != 0)
      throw py::error_already_set();
  }
  std::chrono::steady_clock::time_point last_check_ = std::chrono::steady_clock::now();
};

// Runs the pipeline on points and polygons already read; `input` names them in the documents.
Result run(std::vector<Point> points, std::vector<std::vector<std::size_t> > polygons, const std::string& input,
           const py::dict& keywords)
{
  Result result;
  result.options = options_of(keywords);
  result.run = std::make_shared<Pipeline_result>();
  Pipeline_result& r = *result.run;
  r.input = input;
  r.points = std::move(points);
  r.polygons = std::move(polygons);
  {
    py::gil_scoped_release release;
    Interruptible_progress progress(result.options.skeletonization.max_iterations);
    run_pipeline(
      r, result.options, progress, [&](const std::string& line) { result.warnings.push_back(line); },
      [&](const std::string& line) { result.notices.push_back(line); });
  }
  return result;
}

Result skeletonize_arrays(const py::array_t<double, py::array::c_style | py::array::forcecast>& vertices,
                          const py::object& faces, const py::dict& keywords)
{
  if(vertices.ndim() != 2 || vertices.shape(1) != 3)
    throw py::value_error("vertices must be an array of shape (n, 3), got " + std::string(py::str(py::make_tuple(vertices.shape(0))))
                          + " with " + std::to_string(vertices.ndim()) + " dimension(s)");
  const auto v = vertices.unchecked<2>();
  std::vector<Point> points;
  points.reserve(static_cast<std::size_t>(v.shape(0)));
  for(py::ssize_t i = 0; i < v.shape(0); ++i)
    points.emplace_back(v(i, 0), v(i, 1), v(i, 2));
  std::vector<std::vector<std::size_t> > polygons;
  if(!faces.is_none())
  {
    const auto f = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(faces);
    if(!f || f.ndim() != 2 || (f.shape(0) > 0 && f.shape(1) < 3))
      throw py::value_error("faces must be an integer array of shape (m, k), k >= 3 (triangles: k = 3), or None for a point cloud");
    const auto a = f.unchecked<2>();
    polygons.reserve(static_cast<std::size_t>(a.shape(0)));
    for(py::ssize_t i = 0; i < a.shape(0); ++i)
    {
      polygons.emplace_back();
      for(py::ssize_t c = 0; c < a.shape(1); ++c)
      {
        if(a(i, c) < 0 || a(i, c) >= v.shape(0))
          throw Error(Error::EMPTY_MESH, "face " + std::to_string(i) + " refers to vertex " + std::to_string(a(i, c))
                                           + ", but there are " + std::to_string(v.shape(0)) + " vertices (0 to "
                                           + std::to_string(v.shape(0) - 1) + ")");
        polygons.back().push_back(static_cast<std::size_t>(a(i, c)));
      }
    }
  }
  return run(std::move(points), std::move(polygons), std::string(), keywords);
}

// The tool's reader; CGAL's own complaints on stderr are left where they are (a library must not
// swap a process's streams).
void read(const std::string& path, std::vector<Point>& points, std::vector<std::vector<std::size_t> >& polygons)
{
  py::gil_scoped_release release;
  CGAL::read_polygon_soup_for_skeletonization(path, points, polygons);
}

Result skeletonize_file(const std::string& path, const py::dict& keywords)
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  read(path, points, polygons);
  return run(std::move(points), std::move(polygons), path, keywords);
}

// (vertices, faces): faces as an (m, k) array when every face has k corners, else a list of arrays.
py::tuple read_mesh(const std::string& path)
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  read(path, points, polygons);
  bool uniform = true;
  for(const auto& polygon : polygons)
    uniform = uniform && polygon.size() == polygons.front().size();
  if(!uniform)
  {
    py::list faces;
    for(const auto& polygon : polygons)
      faces.append(index_array(polygon));
    return py::make_tuple(points_array(points), faces);
  }
  const py::ssize_t k = polygons.empty() ? 3 : static_cast<py::ssize_t>(polygons.front().size());
  py::array_t<long long> faces({static_cast<py::ssize_t>(polygons.size()), k});
  auto m = faces.mutable_unchecked<2>();
  for(std::size_t i = 0; i < polygons.size(); ++i)
    for(py::ssize_t c = 0; c < k; ++c)
      m(static_cast<py::ssize_t>(i), c) = static_cast<long long>(polygons[i][static_cast<std::size_t>(c)]);
  return py::make_tuple(points_array(points), faces);
}

// Writes one output like the tool does: into a temporary file beside it, then renamed, and never
// over the file the skeleton was read from.
void write_file(const Result& result, const std::string& path, const std::function<void(std::ostream&)>& write)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  if(!result.run->input.empty() && fs::exists(path, ec) && fs::equivalent(path, result.run->input, ec))
    throw Error(Error::INVALID_PARAMETER, path + " is the input file; refusing to overwrite it");
  bool ok;
  {
    py::gil_scoped_release release;
    ok = write_through_temporary(path, temporary_path(path), write);
  }
  if(!ok)
  {
    PyErr_SetFromErrnoWithFilename(PyExc_OSError, path.c_str());
    throw py::error_already_set();
  }
}

std::string json_of(const Result& result)
{
  std::ostringstream out;
  write_result_JSON(out, *result.run, result.options);
  return out.str();
}

const char* kind_name(Error::Kind kind)
{
  switch(kind)
  {
    case Error::EMPTY_MESH: return "empty_mesh";
    case Error::NOT_TRIANGLE_MESH: return "not_triangle_mesh";
    case Error::OPEN_MESH: return "open_mesh";
    case Error::NON_MANIFOLD: return "non_manifold";
    case Error::NON_FINITE_POINT: return "non_finite_point";
    case Error::SOLVER_FAILURE: return "solver_failure";
    case Error::INVALID_PARAMETER: return "invalid_parameter";
    case Error::WRONG_STEP_ORDER: return "wrong_step_order";
    case Error::COORDINATE_OUT_OF_RANGE: return "coordinate_out_of_range";
  }
  return "unknown";
}

} // namespace

PYBIND11_MODULE(_mesh_contraction_skeletonization, m)
{
  m.doc() = "The compiled part of mesh_contraction_skeletonization; use the package, not this module.";

  static py::exception<Error> error(m, "Error", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try
    {
      if(p)
        std::rethrow_exception(p);
    }
    catch(const Error& e)
    {
      // the kind as an attribute, so that callers need not parse the message
      py::object instance = py::handle(error.ptr())(py::str(e.what()));
      instance.attr("kind") = kind_name(e.kind());
      PyErr_SetObject(error.ptr(), instance.ptr());
    }
    catch(const Usage_error& e)
    {
      py::object instance = py::handle(error.ptr())(py::str(e.message));
      instance.attr("kind") = "invalid_parameter";
      PyErr_SetObject(error.ptr(), instance.ptr());
    }
  });

  m.def("default_options", &default_options);
  m.def("skeletonize_arrays", &skeletonize_arrays, py::arg("vertices"), py::arg("faces"), py::arg("options"));
  m.def("skeletonize_file", &skeletonize_file, py::arg("path"), py::arg("options"));
  m.def("read_mesh", &read_mesh, py::arg("path"));

  py::class_<Result>(m, "Result")
    .def_property_readonly("positions", [](const Result& s) {
      std::vector<Point> p;
      for(std::size_t k = 0; k < boost::num_vertices(s.run->skeleton); ++k)
        p.push_back(s.run->skeleton[k].point);
      return points_array(p);
    })
    .def_property_readonly("radii", [](const Result& s) {
      std::vector<double> radii;
      for(std::size_t k = 0; k < boost::num_vertices(s.run->skeleton); ++k)
        radii.push_back(s.run->skeleton[k].radius);
      return array_of(radii);
    })
    .def_property_readonly("edges", [](const Result& s) {
      py::array_t<long long> a({static_cast<py::ssize_t>(s.run->edges.size()), py::ssize_t(2)});
      auto m = a.mutable_unchecked<2>();
      for(std::size_t j = 0; j < s.run->edges.size(); ++j)
      {
        m(static_cast<py::ssize_t>(j), 0) = static_cast<long long>(s.run->edges[j].first);
        m(static_cast<py::ssize_t>(j), 1) = static_cast<long long>(s.run->edges[j].second);
      }
      return a;
    })
    .def_property_readonly("node_of_vertex", [](const Result& s) { return index_array(s.run->node_of_input); })
    .def_property_readonly("bone_of_vertex",
                           [](const Result& s) { return index_array(joints_of_input_vertices(*s.run, s.options.prune)); })
    .def_property_readonly("contracted_vertices", [](const Result& s) { return points_array(s.run->contracted_points); })
    .def_property_readonly("branches", [](const Result& s) {
      py::list branches;
      for(std::size_t b = 0; b < s.run->branches.size(); ++b)
      {
        const CGAL::Skeleton_branch& branch = s.run->branches[b];
        py::dict d;
        d["id"] = b;
        d["nodes"] = index_array(branch.nodes);
        d["length"] = branch.length;
        d["volume"] = branch.volume;
        d["path_volume"] = branch.path_volume;
        d["is_cycle"] = branch.is_cycle;
        branches.append(d);
      }
      return branches;
    })
    .def_property_readonly("node_count", [](const Result& s) { return boost::num_vertices(s.run->skeleton); })
    .def_property_readonly("root", [](const Result& s) { return s.run->root; })
    .def_property_readonly("joint_positions", [](const Result& s) {
      std::vector<Point> p;
      for(const auto& joint : s.run->bones.joints)
        p.push_back(joint.position);
      return points_array(p);
    })
    .def_property_readonly("joint_parents", [](const Result& s) {
      std::vector<long long> parents;
      for(const auto& joint : s.run->bones.joints)
        parents.push_back(joint.parent);
      return array_of(parents);
    })
    .def_property_readonly("joint_nodes", [](const Result& s) {
      std::vector<std::size_t> nodes;
      for(const auto& joint : s.run->bones.joints)
        nodes.push_back(s.run->written_of_pruned[joint.node]);
      return index_array(nodes);
    })
    .def_property_readonly("root_joint", [](const Result& s) { return s.run->bones.root; })
    .def_property_readonly("tunnels", [](const Result& s) { return s.run->tunnels; })
    .def_property_readonly("cycles", [](const Result& s) { return s.run->cycles; })
    .def_property_readonly("converged", [](const Result& s) { return s.run->converged; })
    .def_property_readonly("iterations", [](const Result& s) { return s.run->iterations; })
    .def_property_readonly("warnings", [](const Result& s) { return s.warnings; })
    .def_property_readonly("notices", [](const Result& s) { return s.notices; })
    .def("to_json", &json_of)
    .def("write_json", [](const Result& s, const std::string& path) {
      write_file(s, path, [&](std::ostream& out) { write_result_JSON(out, *s.run, s.options); });
    })
    .def("write_obj", [](const Result& s, const std::string& path) {
      write_file(s, path, [&](std::ostream& out) { write_skeleton_OBJ(out, *s.run); });
    })
    .def("write_polylines", [](const Result& s, const std::string& path) {
      write_file(s, path, [&](std::ostream& out) { write_skeleton_polylines(out, *s.run); });
    })
    .def("write_correspondence", [](const Result& s, const std::string& path) {
      write_file(s, path, [&](std::ostream& out) { write_correspondence_CSV(out, *s.run); });
    })
    .def("write_contracted", [](const Result& s, const std::string& path) {
      write_file(s, path, [&](std::ostream& out) { write_contracted_OFF(out, *s.run); });
    })
    .def("write_closed_mesh", [](const Result& s, const std::string& path) {
      write_file(s, path, [&](std::ostream& out) { write_closed_mesh_OFF(out, *s.run); });
    })
    .def(
      "write_svg",
      [](const Result& s, const std::string& path, bool bones) {
        write_file(s, path, [&](std::ostream& out) { write_skeleton_SVG(out, *s.run, bones); });
      },
      py::arg("path"), py::arg("bones") = false)
    .def("write_swc", [](const Result& s, const std::string& path) {
      write_file(s, path, [&](std::ostream& out) { write_SWC(out, *s.run); });
    })
    .def("write_bvh", [](const Result& s, const std::string& path) {
      write_file(s, path, [&](std::ostream& out) { write_BVH(out, *s.run); });
    })
    .def("write_gltf", [](const Result& s, const std::string& path) {
      write_file(s, path, [&](std::ostream& out) { write_skinned_glTF(out, *s.run, s.options.prune); });
    });
}
