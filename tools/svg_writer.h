// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// === A picture of a mesh and its skeleton, without a 3D viewer
//
// Three orthographic views side by side (front: looking down -z; side: looking down -x; top: looking
// down -y). In each view the triangles are painted back to front (painter's algorithm on the mean
// depth of each triangle), shaded by |n . view| so that either orientation looks lit; the skeleton is
// drawn on top: edges, then one circle per node whose radius is the node's local thickness, with
// terminals (degree 1), junctions (degree >= 3) and isolated nodes (degree 0) in their own colours.
// Plain SVG 1.1, no scripts, no external resources.

#ifndef MCS_TOOLS_SVG_WRITER_H
#define MCS_TOOLS_SVG_WRITER_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace mcs_tool {

struct Svg_scene
{
  std::vector<std::array<double, 3> > mesh_points;
  std::vector<std::array<std::size_t, 3> > triangles;
  std::vector<std::array<double, 3> > node_points;
  std::vector<double> node_radii;
  std::vector<std::pair<std::size_t, std::size_t> > edges;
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

} // namespace svg_detail

/// Writes `scene` as an SVG document to `out`.
inline void write_svg(std::ostream& out, const Svg_scene& scene)
{
  using svg_detail::number;
  using svg_detail::project;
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
  for(const auto& p : scene.mesh_points)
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
    for(const auto& e : scene.edges)
    {
      const std::array<double, 3> s = screen(scene.node_points[e.first]);
      const std::array<double, 3> t = screen(scene.node_points[e.second]);
      out << "<line x1=\"" << number(s[0]) << "\" y1=\"" << number(s[1]) << "\" x2=\"" << number(t[0])
          << "\" y2=\"" << number(t[1]) << "\"/>\n";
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
    out << "</g>\n</g>\n";
  }

  // Legend.
  const double ly = 24.;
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
