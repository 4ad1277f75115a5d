// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// === A picture of a mesh and its skeleton, without a 3D viewer
//
// Three orthographic views side by side (front: looking down -z; side: looking down -x; top: looking
// down -y). In each view the triangles are painted back to front (painter's algorithm on the mean
// depth of each triangle), shaded by |n . view| so that either orientation looks lit; the skeleton is
// drawn on top: edges, coloured by branch, then one circle per node whose radius is the node's local
// thickness, with terminals (degree 1), junctions (degree >= 3) and isolated nodes (degree 0) in their
// own colours, the root as a ring, and, when given, the bone skeleton as wide translucent bones with
// a square at each joint.
// Plain SVG 1.1, no scripts, no external resources.
//
// Every triangle is a polygon of about 95 bytes in each of the three views, so a large mesh would
// give a picture of hundreds of MB (830k triangles: 236 MB). A mesh of more than
// `svg_max_triangles` triangles is therefore drawn simplified by vertex clustering (Rossignac and
// Borrel 1993): its vertices are snapped to a uniform grid, each occupied cell becomes one vertex at
// the mean of its vertices, triangles whose corners fall into fewer than three cells and repeated
// triangles are dropped. The cell is chosen so that at most `svg_max_triangles` remain; the result
// covers the surface to within a cell (below 3 pixels at that size), so the silhouette stays as it
// was, and it depends only on the mesh (no randomness). Smaller meshes are drawn as they are.

#ifndef MCS_TOOLS_SVG_WRITER_H
#define MCS_TOOLS_SVG_WRITER_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <ostream>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace mcs_tool {

/// The most triangles the picture draws (in each view): 3 x 15,000 polygons, about 4.5 MB.
constexpr std::size_t svg_max_triangles = 15000;

struct Svg_scene
{
  std::vector<std::array<double, 3> > mesh_points;
  std::vector<std::array<std::size_t, 3> > triangles;
  std::vector<std::array<double, 3> > node_points;
  std::vector<double> node_radii;
  std::vector<std::pair<std::size_t, std::size_t> > edges;
  std::vector<std::size_t> edge_branch; // per edge, its branch (colours cycle); empty: all dark
  std::size_t root = std::numeric_limits<std::size_t>::max(); // a node, or none
  std::vector<std::array<double, 3> > joint_points; // the bone skeleton, if drawn
  std::vector<std::ptrdiff_t> joint_parents;        // -1 at the root
  std::string title;
};

namespace svg_detail {

// Screen coordinates (right, up) and depth (towards the viewer) of p in view `view`.
inline std::array<double, 3> project(const std::array<double, 3>& p, int view)
{
  switch(view)
  {
  case 0: return {p[0], p[1], p[2]};   // front: camera on +z
  case 1: return {-p[2], p[1], p[0]};  // side: camera on +x
  default: return {p[0], -p[2], p[1]}; // top: camera on +y
  }
}

inline std::string number(double x)
{
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.2f", x);
  return buffer;
}

inline std::string escape(const std::string& s)
{
  std::string out;
  for(char c : s)
  {
    switch(c)
    {
    case '&': out += "&amp;"; break;
    case '<': out += "&lt;"; break;
    case '>': out += "&gt;"; break;
    case '"': out += "&quot;"; break;
    default: out += c;
    }
  }
  return out;
}

struct Triangle_hash
{
  std::size_t operator()(const std::array<std::size_t, 3>& t) const
  {
    std::size_t h = t[0];
    h = h * 1000003u ^ t[1];
    return h * 1000003u ^ t[2];
  }
};

// Vertex clustering of (points, triangles) on a grid of cell `cell`: the simplified triangles, in
// the order of the triangles they come from, their corners indices into `cluster_points`.
inline std::vector<std::array<std::size_t, 3> > cluster(const std::vector<std::array<double, 3> >& points,
                                                         const std::vector<std::array<std::size_t, 3> >& triangles,
                                                         const std::array<double, 3>& lo, double cell,
                                                         std::vector<std::array<double, 3> >& cluster_points)
{
  std::unordered_map<std::uint64_t, std::size_t> cluster_of_cell;
  std::vector<std::size_t> cluster_of_point(points.size());
  std::vector<std::size_t> size;
  cluster_points.clear();
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    std::uint64_t key = 0;
    for(int k = 0; k < 3; ++k) // 21 bits per axis: the grid has at most 2^20 cells per side
      key = key << 21 | static_cast<std::uint64_t>(std::floor((points[i][k] - lo[k]) / cell));
    const auto inserted = cluster_of_cell.emplace(key, cluster_points.size());
    if(inserted.second)
    {
      cluster_points.push_back({0., 0., 0.});
      size.push_back(0);
    }
    const std::size_t c = inserted.first->second;
    cluster_of_point[i] = c;
    for(int k = 0; k < 3; ++k)
      cluster_points[c][k] += points[i][k];
    ++size[c];
  }
  for(std::size_t c = 0; c < cluster_points.size(); ++c)
    for(int k = 0; k < 3; ++k)
      cluster_points[c][k] /= static_cast<double>(size[c]);
  std::vector<std::array<std::size_t, 3> > kept;
  std::unordered_set<std::array<std::size_t, 3>, Triangle_hash> seen;
  for(const auto& t : triangles)
  {
    const std::array<std::size_t, 3> c = {cluster_of_point[t[0]], cluster_of_point[t[1]], cluster_of_point[t[2]]};
    if(c[0] == c[1] || c[1] == c[2] || c[0] == c[2])
      continue;
    std::array<std::size_t, 3> sorted = c;
    std::sort(sorted.begin(), sorted.end());
    if(seen.insert(sorted).second)
      kept.push_back(c);
  }
  return kept;
}

// `scene` with its mesh simplified to at most `max_triangles` triangles (see the file's comment).
inline Svg_scene simplified(const Svg_scene& scene, std::size_t max_triangles)
{
  std::array<double, 3> lo, hi;
  lo.fill(std::numeric_limits<double>::infinity());
  hi.fill(-std::numeric_limits<double>::infinity());
  for(const auto& p : scene.mesh_points)
    for(int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  double area = 0.;
  for(const auto& t : scene.triangles)
  {
    const auto& a = scene.mesh_points[t[0]];
    const auto& b = scene.mesh_points[t[1]];
    const auto& c = scene.mesh_points[t[2]];
    const std::array<double, 3> u = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const std::array<double, 3> v = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    area += 0.5 * std::sqrt(std::pow(u[1] * v[2] - u[2] * v[1], 2) + std::pow(u[2] * v[0] - u[0] * v[2], 2)
                            + std::pow(u[0] * v[1] - u[1] * v[0], 2));
  }
  Svg_scene result = scene;
  if(!(extent > 0.) || !std::isfinite(extent) || !std::isfinite(area))
    return result;
  // About two triangles per occupied cell, and area / cell^2 cells on the surface; then coarser
  // until the budget holds (a few rounds; never finer than 2^-20 of the extent).
  double cell = std::max(std::sqrt(2. * area / static_cast<double>(max_triangles)), extent / (1 << 20));
  for(;;)
  {
    std::vector<std::array<double, 3> > points;
    std::vector<std::array<std::size_t, 3> > triangles = cluster(scene.mesh_points, scene.triangles, lo, cell, points);
    if(triangles.size() <= max_triangles || cell > extent)
    {
      result.mesh_points.swap(points);
      result.triangles.swap(triangles);
      return result;
    }
    cell *= 1.1 * std::sqrt(static_cast<double>(triangles.size()) / static_cast<double>(max_triangles));
  }
}

} // namespace svg_detail

/// Writes `scene` as an SVG document to `out`; a mesh of more than `svg_max_triangles` triangles is
/// drawn simplified (see the file's comment), with a note in the picture.
inline void write_svg(std::ostream& out, const Svg_scene& input_scene)
{
  using svg_detail::number;
  using svg_detail::project;
  const bool simplify = input_scene.triangles.size() > svg_max_triangles;
  const Svg_scene simplified_scene = simplify ? svg_detail::simplified(input_scene, svg_max_triangles) : Svg_scene();
  const Svg_scene& scene = simplify ? simplified_scene : input_scene;
  const double panel = 360., margin = 20., header = 40., footer = 30.;
  const char* const view_names[3] = {"front (x right, y up)", "side (-z right, y up)", "top (x right, -z up)"};

  // One scale for all views, from the bounding box of mesh and skeleton.
  std::array<double, 3> lo, hi;
  lo.fill(std::numeric_limits<double>::infinity());
  hi.fill(-std::numeric_limits<double>::infinity());
  auto extend = [&](const std::array<double, 3>& p) {
    for(int i = 0; i < 3; ++i)
    {
      lo[i] = std::min(lo[i], p[i]);
      hi[i] = std::max(hi[i], p[i]);
    }
  };
  for(const auto& p : input_scene.mesh_points) // the simplified mesh's frame is the mesh's
    extend(p);
  for(const auto& p : scene.node_points)
    extend(p);
  double extent = 0.;
  for(int i = 0; i < 3; ++i)
    extent = std::max(extent, hi[i] - lo[i]);
  if(!(extent > 0.) || !std::isfinite(extent))
    extent = 1.;
  const double scale = (panel - 2. * margin) / extent;
  const std::array<double, 3> centre = {(lo[0] + hi[0]) / 2., (lo[1] + hi[1]) / 2., (lo[2] + hi[2]) / 2.};

  std::vector<std::size_t> degree(scene.node_points.size(), 0);
  for(const auto& e : scene.edges)
  {
    ++degree[e.first];
    ++degree[e.second];
  }

  const double width = 3. * panel, height = header + panel + footer;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << number(width) << "\" height=\""
      << number(height) << "\" viewBox=\"0 0 " << number(width) << ' ' << number(height) << "\">\n"
      << "<title>" << svg_detail::escape(scene.title) << "</title>\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << number(margin) << "\" y=\"24\" font-family=\"sans-serif\" font-size=\"16\">"
      << svg_detail::escape(scene.title) << "</text>\n";

  for(int view = 0; view < 3; ++view)
  {
    const double ox = view * panel + panel / 2., oy = header + panel / 2.;
    const std::array<double, 3> c = project(centre, view);
    auto screen = [&](const std::array<double, 3>& p) {
      const std::array<double, 3> q = project(p, view);
      return std::array<double, 3>{ox + (q[0] - c[0]) * scale, oy - (q[1] - c[1]) * scale, q[2]};
    };
    out << "<g>\n<text x=\"" << number(view * panel + margin) << "\" y=\"" << number(header + panel + 18.)
        << "\" font-family=\"sans-serif\" font-size=\"12\" fill=\"#444\">" << view_names[view] << "</text>\n";
    if(simplify && view == 0)
      out << "<text x=\"" << number(margin) << "\" y=\"36\" font-family=\"sans-serif\" font-size=\"10\" fill=\"#444\">mesh drawn simplified: "
          << scene.triangles.size() << " of " << input_scene.triangles.size() << " triangles</text>\n";

    // Painter's algorithm: far triangles first.
    std::vector<std::pair<double, std::size_t> > order;
    order.reserve(scene.triangles.size());
    for(std::size_t t = 0; t < scene.triangles.size(); ++t)
    {
      double depth = 0.;
      for(std::size_t v : scene.triangles[t])
        depth += project(scene.mesh_points[v], view)[2];
      order.emplace_back(depth, t);
    }
    std::sort(order.begin(), order.end());
    out << "<g stroke-width=\"0.3\" stroke-linejoin=\"round\">\n";
    for(const auto& entry : order)
    {
      const auto& t = scene.triangles[entry.second];
      const std::array<double, 3> a = project(scene.mesh_points[t[0]], view);
      const std::array<double, 3> b = project(scene.mesh_points[t[1]], view);
      const std::array<double, 3> d = project(scene.mesh_points[t[2]], view);
      const std::array<double, 3> u = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      const std::array<double, 3> w = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
      const std::array<double, 3> n = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
      const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      const double lit = length > 0. ? std::abs(n[2]) / length : 0.; // view direction is the depth axis
      const int grey = static_cast<int>(170. + 70. * lit);
      char colour[16];
      std::snprintf(colour, sizeof(colour), "#%02x%02x%02x", grey, grey, std::min(255, grey + 10));
      out << "<polygon points=\"";
      for(std::size_t v : t)
      {
        const std::array<double, 3> s = screen(scene.mesh_points[v]);
        out << number(s[0]) << ',' << number(s[1]) << ' ';
      }
      out << "\" fill=\"" << colour << "\" stroke=\"" << colour << "\"/>\n";
    }
    out << "</g>\n<g stroke=\"#202020\" stroke-width=\"1.5\" stroke-linecap=\"round\">\n";
    // dark, saturated colours that stay apart from the node markers' red, blue and green
    static const char* const branch_colours[8] = {"#202020", "#9467bd", "#8c564b", "#e377c2",
                                                  "#7f7f7f", "#bcbd22", "#17becf", "#ff7f0e"};
    for(std::size_t j = 0; j < scene.edges.size(); ++j)
    {
      const auto& e = scene.edges[j];
      const std::array<double, 3> s = screen(scene.node_points[e.first]);
      const std::array<double, 3> t = screen(scene.node_points[e.second]);
      out << "<line x1=\"" << number(s[0]) << "\" y1=\"" << number(s[1]) << "\" x2=\"" << number(t[0])
          << "\" y2=\"" << number(t[1]) << "\"";
      if(j < scene.edge_branch.size())
        out << " stroke=\"" << branch_colours[scene.edge_branch[j] % 8] << "\"";
      out << "/>\n";
    }
    out << "</g>\n<g stroke-width=\"0.8\">\n";
    for(std::size_t k = 0; k < scene.node_points.size(); ++k)
    {
      const char* colour = degree[k] == 1 ? "#d62728" : degree[k] >= 3 ? "#1f5fd6" : degree[k] == 0 ? "#8e44ad" : "#2ca02c";
      const std::array<double, 3> s = screen(scene.node_points[k]);
      const double r = k < scene.node_radii.size() && std::isfinite(scene.node_radii[k]) ? scene.node_radii[k] * scale : 0.;
      // The thickness circle, faint, then a marker so that thin nodes stay visible.
      out << "<circle cx=\"" << number(s[0]) << "\" cy=\"" << number(s[1]) << "\" r=\"" << number(std::max(r, 1.5))
          << "\" fill=\"" << colour << "\" fill-opacity=\"0.07\" stroke=\"" << colour << "\" stroke-opacity=\"0.4\"/>\n"
          << "<circle cx=\"" << number(s[0]) << "\" cy=\"" << number(s[1]) << "\" r=\""
          << (degree[k] == 2 ? "1.5" : "3.5") << "\" fill=\"" << colour << "\" stroke=\"none\"/>\n";
    }
    out << "</g>\n";
    if(scene.root < scene.node_points.size())
    {
      const std::array<double, 3> s = screen(scene.node_points[scene.root]);
      out << "<circle cx=\"" << number(s[0]) << "\" cy=\"" << number(s[1])
          << "\" r=\"7\" fill=\"none\" stroke=\"#000000\" stroke-width=\"2\"/>\n";
    }
    if(!scene.joint_points.empty())
    {
      out << "<g stroke=\"#ff7f0e\" stroke-opacity=\"0.6\" stroke-width=\"5\" stroke-linecap=\"round\">\n";
      for(std::size_t j = 0; j < scene.joint_points.size(); ++j)
        if(j < scene.joint_parents.size() && scene.joint_parents[j] >= 0)
        {
          const std::array<double, 3> s = screen(scene.joint_points[static_cast<std::size_t>(scene.joint_parents[j])]);
          const std::array<double, 3> t = screen(scene.joint_points[j]);
          out << "<line x1=\"" << number(s[0]) << "\" y1=\"" << number(s[1]) << "\" x2=\"" << number(t[0])
              << "\" y2=\"" << number(t[1]) << "\"/>\n";
        }
      out << "</g>\n<g fill=\"#ff7f0e\" stroke=\"#000000\" stroke-width=\"0.8\">\n";
      for(const auto& p : scene.joint_points)
      {
        const std::array<double, 3> s = screen(p);
        out << "<rect x=\"" << number(s[0] - 3.5) << "\" y=\"" << number(s[1] - 3.5) << "\" width=\"7\" height=\"7\"/>\n";
      }
      out << "</g>\n";
    }
    out << "</g>\n";
  }

  // Legend.
  const double ly = 24.;
  if(scene.root < scene.node_points.size())
    out << "<circle cx=\"" << number(width - 380.) << "\" cy=\"" << number(ly - 4.)
        << "\" r=\"5\" fill=\"none\" stroke=\"#000000\" stroke-width=\"2\"/><text x=\"" << number(width - 372.) << "\" y=\""
        << number(ly) << "\" font-family=\"sans-serif\" font-size=\"11\">root</text>\n";
  if(!scene.joint_points.empty())
    out << "<rect x=\"" << number(width - 450.) << "\" y=\"" << number(ly - 8.5)
        << "\" width=\"7\" height=\"7\" fill=\"#ff7f0e\" stroke=\"#000000\" stroke-width=\"0.8\"/><text x=\""
        << number(width - 440.) << "\" y=\"" << number(ly) << "\" font-family=\"sans-serif\" font-size=\"11\">joint</text>\n";
  const char* const labels[4] = {"terminal", "junction", "regular", "isolated"};
  const char* const colours[4] = {"#d62728", "#1f5fd6", "#2ca02c", "#8e44ad"};
  for(int i = 0; i < 4; ++i)
  {
    const double lx = width - 310. + i * 75.;
    out << "<circle cx=\"" << number(lx) << "\" cy=\"" << number(ly - 4.) << "\" r=\"4\" fill=\"" << colours[i]
        << "\"/><text x=\"" << number(lx + 8.) << "\" y=\"" << number(ly) << "\" font-family=\"sans-serif\" "
        << "font-size=\"11\">" << labels[i] << "</text>\n";
  }
  out << "</svg>\n";
}

} // namespace mcs_tool

#endif // MCS_TOOLS_SVG_WRITER_H
