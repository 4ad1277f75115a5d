// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Progress of a whole run of the command-line tool on stderr, from reading the input to writing the
// outputs: on a terminal one status line that rewrites itself ("skeletonize:  42% surgery"), else
// plain lines that a log keeps (the proxy, every contraction iteration, the surgery by quarters,
// every refinement stage; not the tool's own stages, so that a bad input still gets its one-line
// error and nothing else); nothing with --quiet. The library's steps report through the visitor hooks.

#ifndef MCS_TOOLS_PROGRESS_REPORTER_H
#define MCS_TOOLS_PROGRESS_REPORTER_H

#include <CGAL/Mesh_contraction_skeletonization/Mesh_contraction_skeletonization_options.h>

#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

namespace mcs_tool {

class Progress_reporter : public CGAL::Mesh_contraction_skeletonization_visitor
{
public:
  /// `max_iterations` bounds the contraction's share of the percentage.
  Progress_reporter(std::string program, bool quiet, std::size_t max_iterations)
    : program_(std::move(program)), quiet_(quiet), terminal_(isatty(fileno(stderr)) == 1),
      max_iterations_(std::max<std::size_t>(1, max_iterations))
  {}

  ~Progress_reporter() { finish(); }

  /// A stage of the tool itself ("reading the input", "writing the outputs").
  void tool_stage(const std::string& what, double percent)
  {
    percent_ = percent;
    show(what, true);
  }

  void start_step(CGAL::Mesh_contraction_step step)
  {
    switch(step)
    {
      case CGAL::Mesh_contraction_step::PROXY: percent_ = 5.; show("simplifying the mesh to its proxy", false); break;
      case CGAL::Mesh_contraction_step::CONTRACTION: percent_ = 10.; show("contraction", true); break;
      case CGAL::Mesh_contraction_step::SURGERY: percent_ = 50.; show("surgery", true); break;
      case CGAL::Mesh_contraction_step::REFINEMENT: percent_ = 70.; show("refinement", true); break;
    }
  }

  bool contraction_iteration(std::size_t iteration, double volume_ratio)
  {
    percent_ = 10. + 40. * std::min(1., static_cast<double>(iteration) / static_cast<double>(max_iterations_));
    std::ostringstream line;
    line << "contraction iteration " << iteration << ", volume ratio " << std::setprecision(3) << std::scientific
         << volume_ratio;
    show(line.str(), false);
    return true;
  }

  void surgery_progress(double fraction)
  {
    percent_ = 50. + 20. * fraction;
    const int quarter = static_cast<int>(fraction * 4. + 1e-9);
    const bool log_it = quarter > last_quarter_;
    last_quarter_ = std::max(last_quarter_, quarter);
    std::ostringstream line;
    line << "surgery " << static_cast<int>(fraction * 100. + 0.5) << "% of the faces collapsed";
    if(terminal_ || log_it)
      show(line.str(), !log_it);
  }

  void refinement_stage(std::size_t stage, std::size_t stages, const char* name)
  {
    percent_ = 70. + 25. * static_cast<double>(stage - 1) / static_cast<double>(std::max<std::size_t>(1, stages));
    std::ostringstream line;
    line << "refinement stage " << stage << " of " << stages << ": " << name;
    show(line.str(), false);
  }

  /// Ends the status line of a terminal, so that what follows starts on a line of its own.
  void finish()
  {
    if(status_shown_)
      std::cerr << "\r\033[K" << std::flush;
    status_shown_ = false;
  }

private:
  // On a terminal every message replaces the status line; in a log only the lasting ones are kept.
  void show(const std::string& what, bool transient)
  {
    if(quiet_)
      return;
    if(terminal_)
    {
      std::cerr << "\r\033[K" << program_ << ": " << std::setw(3) << static_cast<int>(percent_) << "% " << what
                << std::flush;
      status_shown_ = true;
    }
    else if(!transient)
      std::cerr << program_ << ": " << what << "\n";
  }

  std::string program_;
  bool quiet_, terminal_;
  std::size_t max_iterations_;
  double percent_ = 0.;
  int last_quarter_ = 0;
  bool status_shown_ = false;
};

} // namespace mcs_tool

#endif // MCS_TOOLS_PROGRESS_REPORTER_H
