// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer target: an arbitrary byte string, read as an OFF file by the checked reader, then
// repaired and skeletonized with the invariants of fuzz_checks.h.

#include "fuzz_checks.h"

#include <cstdint>
#include <sstream>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size > 4096)
    return 0;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::vector<mcs_fuzz::Point> points;
  mcs_fuzz::Polygons polygons;
  try
  {
    CGAL::read_OFF_polygon_soup_for_skeletonization(in, "fuzz input", points, polygons);
  }
  catch(const CGAL::Mesh_contraction_skeletonization_error&)
  {
    return 0;
  }
  mcs_fuzz::repair_and_skeletonize(points, polygons, "fuzz input");
  return 0;
}
