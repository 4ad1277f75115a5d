// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// === Reading mesh files for the command-line tool: strict parsers, named errors, file order kept
//
// Part of the tool, not of the library (the library takes polygon soups: repair_triangle_mesh.h).
// This header reads a file as a polygon soup (so that nothing is lost or reordered before the
// repair can record it), with our own strict OFF parsers and checks in front of CGAL's OBJ, PLY, STL
// and XYZ readers where those crash, hang or say nothing useful on malformed files (found by
// fuzzing). Every problem becomes a `Mesh_contraction_skeletonization_error` whose message names the
// file and the first offending element. Used by the tool, the tests, the fuzzers and the benchmarks.

#ifndef MCS_TOOLS_READ_TRIANGLE_MESH_H
#define MCS_TOOLS_READ_TRIANGLE_MESH_H

#include <CGAL/Mesh_contraction_skeletonization/Mesh_contraction_skeletonization_error.h>
#include <CGAL/Mesh_contraction_skeletonization/repair_triangle_mesh.h>

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/IO/read_xyz_points.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/property_map.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
#include <iterator>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

namespace CGAL {

namespace Mesh_contraction_internal {

inline std::string lowercase_extension(const std::string& fname)
{
  const std::size_t dot = fname.find_last_of('.');
  const std::size_t slash = fname.find_last_of("/\\");
  if(dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return std::string();
  std::string ext = fname.substr(dot + 1);
  for(char& c : ext)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// CGAL 5.5's PLY reader goes wrong on some headers it accepts (found by fuzzing the tool's PLY
// input): a property line before any element line (it adds the property to the last element of an
// empty list: a crash), and vertex coordinates x, y or z of a type other than float or double, or a
// halfedge element whose source or target is not a uint (it casts the property to the type it
// expects, and only an assertion checks the result: in release builds it then reads through a null
// pointer; the tool crashed on a PLY file with int coordinates). This scan of the header finds those
// cases first; it returns "" or what is wrong. It also rejects a face element without the list that
// CGAL reads the faces from (vertex_indices or vertex_index, of int or uint indices): CGAL would print
// its own line on stderr before failing, and the user would get two messages. And it rejects an
// element count that is not a plain number or that exceeds the file's size in bytes (every item of
// an element with properties takes at least one byte): CGAL reads "-4" as 2^64 - 4 and then loops
// over the items, and over an element without properties it loops without reading anything, which
// only an optimising compiler removes (a hang in builds at -O1, found by fuzzing). Everything else is
// left to CGAL's reader.
inline std::string ply_header_problem(std::istream& in)
{
  in.seekg(0, std::ios::end);
  const std::streamoff file_size = in.tellg();
  in.seekg(0, std::ios::beg);
  std::string line, element;
  std::size_t line_number = 0, face_element_line = 0;
  bool face_has_indices = false;
  // called where an element's property list ends (at the next element and at end_header)
  auto face_problem = [&]() -> std::string {
    if(face_element_line == 0 || face_has_indices)
      return std::string();
    return "header line " + std::to_string(face_element_line)
           + ": a face element without a list of int or uint vertex_indices";
  };
  while(std::getline(in, line))
  {
    ++line_number;
    std::istringstream words(line);
    std::string keyword;
    if(line_number <= 2 || !(words >> keyword))
      continue; // the signature and the format line, which CGAL checks; an empty line
    const std::string where = "header line " + std::to_string(line_number);
    if(keyword == "end_header")
      return face_problem();
    if(keyword == "element")
    {
      const std::string problem = face_problem();
      if(!problem.empty())
        return problem;
      std::string count;
      words >> element >> count;
      const bool digits = !count.empty() && count.size() <= 18
                          && count.find_first_not_of("0123456789") == std::string::npos;
      if(!digits || (file_size >= 0 && std::stoll(count) > static_cast<long long>(file_size)))
        return where + ": element " + element + " with count '" + count
               + "' (a number of items that the file can hold expected)";
      face_element_line = (element == "face" || element == "faces") ? line_number : 0;
      face_has_indices = false;
      continue;
    }
    if(keyword != "property")
      continue;
    if(element.empty())
      return where + ": a property before any element";
    std::string type, name;
    words >> type >> name;
    if(type == "list")
    {
      std::string entry_type; // "property list <count type> <entry type> <name>"
      words >> entry_type >> name;
      if(face_element_line != 0 && (name == "vertex_indices" || name == "vertex_index")
         && (entry_type == "int" || entry_type == "int32" || entry_type == "uint" || entry_type == "uint32"))
        face_has_indices = true;
    }
    if((element == "vertex" || element == "vertices") && (name == "x" || name == "y" || name == "z")
       && type != "float" && type != "float32" && type != "double" && type != "float64")
      return where + ": vertex coordinate " + name + " of type " + type + " (float or double expected)";
    if(element == "halfedge" && (name == "source" || name == "target") && type != "uint" && type != "uint32")
      return where + ": halfedge " + name + " of type " + type + " (uint expected)";
  }
  return std::string();
}

// A token that strtod reads as NaN or infinity ("nan", "-inf", "1e999", ...). std::istream, which
// CGAL's readers use, rejects most of them, so without this scan a NaN in a file would only give a
// vague "cannot parse" message.
inline bool is_non_finite_token(const std::string& token)
{
  if(token.empty())
    return false;
  char* end = nullptr;
  const double d = std::strtod(token.c_str(), &end);
  return end != token.c_str() && *end == '\0' && !std::isfinite(d);
}

// Index of the first vertex of a text OFF / OBJ / ASCII PLY / ASCII STL stream that has a non-finite
// coordinate, or npos. Only used to explain a failed or suspicious read, so it is lenient.
inline std::size_t first_non_finite_vertex_in_text(std::istream& in, const std::string& ext)
{
  const std::size_t npos = Triangle_mesh_repair_report::npos;
  std::string line;
  auto tokens_of = [](const std::string& l) {
    std::vector<std::string> t;
    std::istringstream s(l.substr(0, l.find('#')));
    std::string w;
    while(s >> w)
      t.push_back(w);
    return t;
  };
  if(ext == "obj" || ext == "xyz")
  {
    std::size_t index = 0;
    while(std::getline(in, line))
    {
      std::vector<std::string> t = tokens_of(line);
      if(t.empty() || (ext == "obj" && t[0] != "v"))
        continue;
      if(ext == "xyz")
        t.insert(t.begin(), "v"); // every line with numbers is a point
      for(std::size_t i = 1; i < t.size() && i <= 3; ++i)
        if(is_non_finite_token(t[i]))
          return index;
      ++index;
    }
    return npos;
  }
  if(ext == "stl")
  {
    // STL has no shared vertices: a vertex is a distinct corner position, numbered in order of
    // first appearance (as CGAL's reader numbers them). Binary if the size matches the header's
    // triangle count, ASCII ("vertex x y z") otherwise.
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::set<std::array<double, 3> > seen;
    auto corner = [&seen](const std::array<double, 3>& c) -> bool {
      if(!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2]))
        return true;
      seen.insert(c);
      return false;
    };
    if(bytes.size() >= 84)
    {
      std::uint32_t count = 0;
      std::memcpy(&count, bytes.data() + 80, 4);
      if(bytes.size() == 84 + 50 * static_cast<std::size_t>(count))
      {
        for(std::size_t t = 0; t < count; ++t)
          for(std::size_t k = 0; k < 3; ++k)
          {
            float xyz[3];
            std::memcpy(xyz, bytes.data() + 84 + 50 * t + 12 + 12 * k, 12);
            if(corner({xyz[0], xyz[1], xyz[2]}))
              return seen.size();
          }
        return npos;
      }
    }
    std::istringstream text(std::string(bytes.begin(), bytes.end()));
    while(std::getline(text, line))
    {
      const std::vector<std::string> t = tokens_of(line);
      if(t.size() < 4 || t[0] != "vertex")
        continue;
      std::array<double, 3> c;
      for(std::size_t i = 0; i < 3; ++i)
        c[i] = std::strtod(t[i + 1].c_str(), nullptr);
      if(corner(c))
        return seen.size();
    }
    return npos;
  }
  if(ext == "off")
  {
    // Header keyword, then "nv nf ne", then nv vertex lines, comments and blank lines anywhere.
    std::vector<std::string> all;
    while(std::getline(in, line))
      for(const std::string& w : tokens_of(line))
        all.push_back(w);
    std::size_t pos = 0;
    if(pos < all.size() && all[pos].find("OFF") != std::string::npos)
      ++pos;
    if(pos + 3 > all.size())
      return npos;
    const long nv = std::strtol(all[pos].c_str(), nullptr, 10);
    pos += 3;
    if(nv <= 0)
      return npos;
    // Each vertex has 3 coordinates (colours or normals may follow; then this scan may misplace
    // later vertices, but NaNs in such files are still found near the right place).
    for(long v = 0; v < nv && pos + 3 <= all.size(); ++v, pos += 3)
      for(std::size_t i = 0; i < 3; ++i)
        if(is_non_finite_token(all[pos + i]))
          return static_cast<std::size_t>(v);
    return npos;
  }
  if(ext == "ply")
  {
    if(!std::getline(in, line) || line.compare(0, 3, "ply") != 0)
      return npos;
    long nv = 0;
    bool ascii = false, in_vertex = false;
    std::vector<std::string> properties;
    while(std::getline(in, line))
    {
      const std::vector<std::string> t = tokens_of(line);
      if(t.empty())
        continue;
      if(t[0] == "format")
        ascii = t.size() > 1 && t[1] == "ascii";
      else if(t[0] == "element")
      {
        in_vertex = t.size() > 2 && t[1] == "vertex";
        if(in_vertex)
          nv = std::strtol(t[2].c_str(), nullptr, 10);
      }
      else if(t[0] == "property" && in_vertex && t.size() > 2)
        properties.push_back(t.back());
      else if(t[0] == "end_header")
        break;
    }
    if(!ascii)
      return npos;
    for(long v = 0; v < nv && std::getline(in, line); ++v)
    {
      const std::vector<std::string> t = tokens_of(line);
      for(std::size_t i = 0; i < t.size() && i < properties.size(); ++i)
        if((properties[i] == "x" || properties[i] == "y" || properties[i] == "z") && is_non_finite_token(t[i]))
          return static_cast<std::size_t>(v);
    }
  }
  return npos;
}

// CGAL's XYZ reader (Point_set_processing_3); a normal after the point is read and dropped.
template <class PointRange>
bool read_XYZ_points(const std::string& fname, PointRange& points)
{
  typedef typename PointRange::value_type Point;
  std::vector<std::pair<Point, typename Kernel_traits<Point>::Kernel::Vector_3> > with_normals;
  if(!CGAL::IO::read_XYZ(fname, std::back_inserter(with_normals),
                         parameters::point_map(First_of_pair_property_map<typename decltype(with_normals)::value_type>())
                           .normal_map(Second_of_pair_property_map<typename decltype(with_normals)::value_type>())))
    return false;
  for(const auto& pn : with_normals)
    points.push_back(pn.first);
  return true;
}

// A strict ASCII OFF parser. CGAL's OFF scanner has undefined behaviour on some malformed input
// (a negative face degree is converted to an unsigned integer; found by our fuzzer), and its errors
// do not say where the file is wrong; this one checks every count and index and names the first
// problem. Accepted: an optional header keyword ending in "OFF" (OFF, COFF, NOFF, STOFF, ...) with
// the counts on the same or the next line; per vertex a line whose first three numbers are the
// coordinates (colours may follow); per face a line "n i_1 ... i_n" (a colour may follow); '#'
// comments and blank lines anywhere.
// A token of a file quoted in a one-line message: at most 20 printable characters.
inline std::string printable(const std::string& token)
{
  std::string out = token.substr(0, 20);
  for(char& c : out)
    if(!std::isprint(static_cast<unsigned char>(c)))
      c = '?';
  return out;
}

template <class PointRange, class PolygonRange>
void parse_ascii_OFF(const std::string& text, const std::string& name, PointRange& points, PolygonRange& polygons)
{
  typedef typename PointRange::value_type Point;
  // Tokens are views into `text`, numbers go through std::from_chars; std::strtod/strtoll only see
  // what from_chars refuses (a leading '+', hexadecimal floats), so the accepted syntax is strtod's.
  // (The first version, with getline and a std::istringstream per line, took 1.5 s on 43 MB.)
  const char* cursor = text.data();
  const char* const text_end = text.data() + text.size();
  std::size_t line_number = 0;
  // std::isspace of the "C" locale, inlined (the library call was 10% of the parse)
  auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; };
  auto next_tokens = [&](std::vector<std::string_view>& t) {
    t.clear();
    while(t.empty() && cursor < text_end)
    {
      const char* eol = static_cast<const char*>(std::memchr(cursor, '\n', static_cast<std::size_t>(text_end - cursor)));
      const char* line_end = eol ? eol : text_end;
      ++line_number;
      const char* comment = static_cast<const char*>(std::memchr(cursor, '#', static_cast<std::size_t>(line_end - cursor)));
      const char* stop = comment ? comment : line_end;
      for(const char* c = cursor; c < stop;)
      {
        while(c < stop && is_space(*c))
          ++c;
        const char* begin = c;
        while(c < stop && !is_space(*c))
          ++c;
        if(c > begin)
          t.emplace_back(begin, static_cast<std::size_t>(c - begin));
      }
      cursor = eol ? eol + 1 : text_end;
    }
    return !t.empty();
  };
  auto where = [&]() { return name + ": line " + std::to_string(line_number) + ": "; };
  // `what` and `number` name the value in the message (composed only on failure: this runs per index)
  auto integer = [&](std::string_view token, long long lo, long long hi, const char* what,
                     std::size_t number = std::size_t(-1)) {
    long long v = 0;
    const auto r = std::from_chars(token.data(), token.data() + token.size(), v);
    bool ok = r.ec == std::errc() && r.ptr == token.data() + token.size();
    if(!ok)
    {
      const std::string copy(token);
      char* end = nullptr;
      errno = 0;
      v = std::strtoll(copy.c_str(), &end, 10);
      ok = end != copy.c_str() && end == copy.c_str() + copy.size() && errno == 0;
    }
    if(!ok || v < lo || v > hi)
      throw Error(Error::EMPTY_MESH, where() + what + (number != std::size_t(-1) ? std::to_string(number) : std::string())
                                       + " '" + printable(std::string(token)) + "' is not an integer in ["
                                       + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return static_cast<std::size_t>(v);
  };
  auto real = [](std::string_view token, double& x) {
    const auto r = std::from_chars(token.data(), token.data() + token.size(), x);
    if(r.ec == std::errc() && r.ptr == token.data() + token.size())
      return true;
    const std::string copy(token);
    char* end = nullptr;
    x = std::strtod(copy.c_str(), &end);
    return end != copy.c_str() && end == copy.c_str() + copy.size();
  };

  std::vector<std::string_view> t;
  if(!next_tokens(t))
    throw Error(Error::EMPTY_MESH, name + ": the input is empty");
  std::size_t first = 0;
  if(t[0].size() >= 3 && t[0].compare(t[0].size() - 3, 3, "OFF") == 0)
  {
    first = 1;
    if(t.size() == 1)
    {
      // The counts are on the next line.
      if(!next_tokens(t))
        throw Error(Error::EMPTY_MESH, name + ": truncated after the OFF header");
      first = 0;
    }
  }
  else if(!std::isdigit(static_cast<unsigned char>(t[0][0])))
    throw Error(Error::EMPTY_MESH, name + ": not an OFF file (it starts with '" + printable(std::string(t[0])) + "')");
  if(t.size() < first + 2)
    throw Error(Error::EMPTY_MESH, where() + "expected the numbers of vertices and faces");
  // Each vertex and face takes at least 2 characters of the file: larger counts are lies that would
  // only make us allocate.
  const long long limit = static_cast<long long>(text.size() / 2 + 1);
  const std::size_t nv = integer(t[first], 0, limit, "number of vertices");
  const std::size_t nf = integer(t[first + 1], 0, limit, "number of faces");
  points.clear();
  polygons.clear();
  points.reserve(nv);
  polygons.reserve(nf);
  for(std::size_t v = 0; v < nv; ++v)
  {
    if(!next_tokens(t))
      throw Error(Error::EMPTY_MESH, name + ": truncated: " + std::to_string(nv) + " vertices announced, "
                                       + std::to_string(v) + " found");
    if(t.size() < 3)
      throw Error(Error::EMPTY_MESH, where() + "vertex " + std::to_string(v) + " has fewer than 3 coordinates");
    double c[3];
    for(int i = 0; i < 3; ++i)
    {
      if(!real(t[i], c[i]))
        throw Error(Error::EMPTY_MESH, where() + "vertex " + std::to_string(v) + ": '" + printable(std::string(t[i]))
                                         + "' is not a number");
      if(!std::isfinite(c[i]))
        throw Error(Error::NON_FINITE_POINT,
                    name + ": vertex " + std::to_string(v) + " has a non-finite coordinate (NaN or infinity)");
    }
    points.push_back(Point(c[0], c[1], c[2]));
  }
  for(std::size_t f = 0; f < nf; ++f)
  {
    if(!next_tokens(t))
      throw Error(Error::EMPTY_MESH, name + ": truncated: " + std::to_string(nf) + " faces announced, "
                                       + std::to_string(f) + " found");
    const std::size_t degree = integer(t[0], 1, static_cast<long long>(std::max<std::size_t>(nv, 1)),
                                       "the vertex count of face ", f);
    if(t.size() < degree + 1)
      throw Error(Error::EMPTY_MESH, where() + "face " + std::to_string(f) + " announces " + std::to_string(degree)
                                       + " vertices but lists " + std::to_string(t.size() - 1));
    polygons.emplace_back();
    auto& polygon = polygons.back();
    polygon.reserve(degree);
    for(std::size_t i = 1; i <= degree; ++i)
      polygon.push_back(integer(t[i], 0, static_cast<long long>(nv) - 1, "a vertex index of face ", f));
  }
}


// Binary OFF ("OFF BINARY" on the first line, then 32-bit big-endian integers and floats: the counts
// of vertices, faces and edges, 3 coordinates per vertex, per face its degree, the indices and a
// colour count followed by that many floats). Our own reader for the same reason as the ASCII one:
// CGAL's has undefined behaviour on huge counts (signed overflow, found by our fuzzer). Headers with
// colours, normals or texture coordinates per vertex (COFF, NOFF, STOFF ...) are refused.
template <class PointRange, class PolygonRange>
void parse_binary_OFF(const std::string& text, const std::string& name, PointRange& points, PolygonRange& polygons)
{
  typedef typename PointRange::value_type Point;
  const std::size_t eol = text.find('\n');
  std::istringstream first_line(text.substr(0, eol));
  std::string keyword, binary;
  first_line >> keyword >> binary;
  if(keyword != "OFF" || binary != "BINARY")
    throw Error(Error::EMPTY_MESH, name + ": binary OFF must start with 'OFF BINARY' (per-vertex colours, normals or "
                                          "texture coordinates are not supported in binary OFF: convert the file to ASCII)");
  std::size_t at = eol + 1;
  auto next_word = [&](const char* what) {
    if(at + 4 > text.size())
      throw Error(Error::EMPTY_MESH, name + ": truncated binary OFF (reading " + what + ")");
    std::uint32_t w = 0;
    for(int k = 0; k < 4; ++k)
      w = (w << 8) | static_cast<unsigned char>(text[at + static_cast<std::size_t>(k)]);
    at += 4;
    return w;
  };
  // every vertex and face takes at least 4 bytes: larger counts are lies that would only allocate
  const std::uint32_t limit = static_cast<std::uint32_t>(std::min<std::size_t>(text.size() / 4, 0x7fffffff));
  const std::uint32_t nv = next_word("the number of vertices"), nf = next_word("the number of faces");
  next_word("the number of edges");
  if(nv > limit || nf > limit)
    throw Error(Error::EMPTY_MESH, name + ": binary OFF announces " + std::to_string(nv) + " vertices and "
                                     + std::to_string(nf) + " faces, more than the file can hold");
  points.clear();
  polygons.clear();
  points.reserve(nv);
  polygons.reserve(nf);
  for(std::uint32_t v = 0; v < nv; ++v)
  {
    float c[3];
    for(float& x : c)
    {
      const std::uint32_t w = next_word("the vertices");
      std::memcpy(&x, &w, sizeof x);
    }
    if(!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2]))
      throw Error(Error::NON_FINITE_POINT,
                  name + ": vertex " + std::to_string(v) + " has a non-finite coordinate (NaN or infinity)");
    points.push_back(Point(c[0], c[1], c[2]));
  }
  for(std::uint32_t f = 0; f < nf; ++f)
  {
    const std::uint32_t degree = next_word("the faces");
    if(degree < 1 || degree > nv)
      throw Error(Error::EMPTY_MESH, name + ": face " + std::to_string(f) + " has " + std::to_string(degree)
                                       + " vertices (binary OFF)");
    polygons.emplace_back();
    auto& polygon = polygons.back();
    polygon.reserve(degree);
    for(std::uint32_t k = 0; k < degree; ++k)
    {
      const std::uint32_t index = next_word("the faces");
      if(index >= nv)
        throw Error(Error::EMPTY_MESH, name + ": face " + std::to_string(f) + " uses vertex " + std::to_string(index)
                                         + " but there are only " + std::to_string(nv) + " vertices");
      polygon.push_back(index);
    }
    const std::uint32_t colours = next_word("the faces");
    if(colours > 4)
      throw Error(Error::EMPTY_MESH, name + ": face " + std::to_string(f) + " has " + std::to_string(colours)
                                       + " colour components (binary OFF allows at most 4)");
    for(std::uint32_t k = 0; k < colours; ++k)
      next_word("the face colours");
  }
}

} // namespace Mesh_contraction_internal

/// Reads an OFF stream as a polygon soup and checks it (the in-memory counterpart of
/// `read_polygon_soup_for_skeletonization()`, used by the fuzzer).
/// \param in the stream
/// \param name names the stream in error messages
/// \param points receives the vertices, in the order of the stream
/// \param polygons receives the faces (indices into `points`)
/// A stream with vertices and no face is a point set (`polygons` stays empty).
/// \throws Mesh_contraction_skeletonization_error if the stream is not valid OFF, is empty, has a
///         non-finite coordinate (the message names the first such vertex) or an out-of-range index.
template <class PointRange, class PolygonRange>
void read_OFF_polygon_soup_for_skeletonization(std::istream& in, const std::string& name,
                                               PointRange& points, PolygonRange& polygons)
{
  typedef Mesh_contraction_skeletonization_error Error;
  points.clear();
  polygons.clear();
  // One read of the right size where the stream can tell it (a file); a growing copy otherwise.
  std::string text;
  const std::istream::pos_type start = in.tellg();
  if(start != std::istream::pos_type(-1) && in.seekg(0, std::ios::end))
  {
    const std::istream::pos_type end = in.tellg();
    in.seekg(start);
    if(end != std::istream::pos_type(-1) && end >= start)
    {
      text.resize(static_cast<std::size_t>(end - start));
      in.read(&text[0], static_cast<std::streamsize>(text.size()));
      text.resize(static_cast<std::size_t>(in.gcount()));
    }
  }
  else
  {
    in.clear();
    std::ostringstream buffer;
    buffer << in.rdbuf();
    text = buffer.str();
  }
  if(text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw Error(Error::EMPTY_MESH, name + ": the input is empty");
  if(text.find("BINARY") != std::string::npos && text.find("BINARY") < text.find('\n'))
  {
    Mesh_contraction_internal::parse_binary_OFF(text, name, points, polygons);
  }
  else
    Mesh_contraction_internal::parse_ascii_OFF(text, name, points, polygons);
  Mesh_contraction_internal::check_polygon_soup(name, points, polygons, false);
}

/// Reads a mesh file (OFF, OBJ, PLY or STL, chosen by the extension, case-insensitive) as a polygon
/// soup, or a point set (XYZ: `x y z` per line, optionally followed by a normal, which is ignored),
/// and checks it. The points keep the order of the file (for STL: the order in which distinct
/// points first appear), so indices into `points` are the file's vertex indices. An OFF or PLY file
/// with vertices and no face, and every XYZ file, give a point set: `polygons` stays empty
/// (`make_skeletonizable_mesh()` wraps it; `repair_triangle_mesh()` refuses it).
/// \param fname the file name
/// \param points receives the vertices
/// \param polygons receives the faces (indices into `points`)
/// \throws Mesh_contraction_skeletonization_error whose message starts with `fname` if the file is
///         missing, unreadable, empty, of an unknown extension, not parseable (truncated, garbage),
///         has no vertex, a non-finite coordinate (the message names the first such vertex) or an
///         out-of-range vertex index.
template <class PointRange, class PolygonRange>
void read_polygon_soup_for_skeletonization(const std::string& fname, PointRange& points, PolygonRange& polygons)
{
  typedef Mesh_contraction_skeletonization_error Error;
  points.clear();
  polygons.clear();
  std::error_code ec;
  if(std::filesystem::is_directory(fname, ec))
    throw Error(Error::EMPTY_MESH, fname + ": is a folder, not a mesh file");
  const std::string ext = Mesh_contraction_internal::lowercase_extension(fname);
  if(ext != "off" && ext != "obj" && ext != "ply" && ext != "stl" && ext != "xyz")
    throw Error(Error::EMPTY_MESH, fname + ": unknown file extension '" + ext
                                     + "' (expected .off, .obj, .ply, .stl or .xyz)");
  {
    std::ifstream probe(fname, std::ios::binary);
    if(!probe)
      throw Error(Error::EMPTY_MESH, fname + ": cannot open the file (missing or unreadable)");
    if(probe.peek() == std::ifstream::traits_type::eof())
      throw Error(Error::EMPTY_MESH, fname + ": the file is empty");
  }
  if(ext == "off")
  {
    std::ifstream in(fname);
    read_OFF_polygon_soup_for_skeletonization(in, fname, points, polygons);
    return;
  }
  if(ext == "ply")
  {
    std::ifstream header(fname, std::ios::binary);
    const std::string problem = Mesh_contraction_internal::ply_header_problem(header);
    if(!problem.empty())
      throw Error(Error::EMPTY_MESH, fname + ": not a valid ply mesh (" + problem + ")");
  }
  bool ok = false;
  try
  {
    if(ext == "xyz")
      ok = Mesh_contraction_internal::read_XYZ_points(fname, points);
    else if(ext == "obj")
      ok = CGAL::IO::read_OBJ(fname, points, polygons);
    else if(ext == "ply")
      ok = CGAL::IO::read_PLY(fname, points, polygons);
    else
      ok = CGAL::IO::read_STL(fname, points, polygons);
  }
  catch(const std::exception&)
  {
    // Some of CGAL's readers throw on malformed numbers; report it like any failed read.
    ok = false;
  }
  std::ifstream scan(fname, std::ios::binary);
  const std::size_t bad = Mesh_contraction_internal::first_non_finite_vertex_in_text(scan, ext);
  if(bad != Triangle_mesh_repair_report::npos)
    throw Error(Error::NON_FINITE_POINT,
                fname + ": vertex " + std::to_string(bad) + " has a non-finite coordinate (NaN or infinity)");
  if(!ok)
    throw Error(Error::EMPTY_MESH, fname + ": not a valid " + ext + " mesh (truncated or malformed)");
  Mesh_contraction_internal::check_polygon_soup(fname, points, polygons, false);
}


/// `read_polygon_soup_for_skeletonization()` followed by `repair_triangle_mesh()`.
/// \param fname the file name (OFF, OBJ, PLY or STL)
/// \param tm receives the closed triangle mesh
/// \param report receives what the repair did and the vertex maps
/// \param np the named parameters of `repair_triangle_mesh()`
/// \throws Mesh_contraction_skeletonization_error naming `fname` and the problem
template <class Point, class NamedParameters = parameters::Default_named_parameters>
void read_and_repair_triangle_mesh(const std::string& fname, Surface_mesh<Point>& tm,
                                   Triangle_mesh_repair_report& report,
                                   const NamedParameters& np = parameters::default_values())
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  read_polygon_soup_for_skeletonization(fname, points, polygons);
  repair_triangle_mesh(points, polygons, tm, report, fname, np);
}

} // namespace CGAL

#endif // MCS_TOOLS_READ_TRIANGLE_MESH_H
