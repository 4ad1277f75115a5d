/// \ingroup PkgMeshContractionSkeletonizationConcepts
/// \cgalConcept
///
/// The visitor that `CGAL::Mesh_contraction_skeletonization` calls during every step: its
/// `operator()`, each step's member function and the named parameter `visitor` of
/// `CGAL::extract_mesh_contraction_skeleton()` take one. It serves progress bars, logging, timing and
/// tests alike; apart from stopping the contraction early, it cannot change the result.
///
/// The calls come in this order: `start_step()` and `end_step()` around each step (the proxy only
/// for a mesh large enough to get one); between them, `contraction_iteration()` after every
/// contraction iteration, `surgery_progress()` about a hundred times during the surgery, and
/// `refinement_stage()` as each refinement stage starts.
///
/// \cgalHasModel `CGAL::Mesh_contraction_skeletonization_visitor` (every hook does nothing: derive
/// from it and hide the hooks you need)
class MeshContractionSkeletonizationVisitor
{
public:
  /// A step starts: `PROXY` (simplification of a large mesh, Section 7), `CONTRACTION` (Section 4),
  /// `SURGERY` (Section 5) or `REFINEMENT` (Section 6). `CGAL::step_name()` gives its name.
  void start_step(CGAL::Mesh_contraction_step step);

  /// The step `step` ends.
  void end_step(CGAL::Mesh_contraction_step step);

  /// A contraction iteration ended; `iteration` counts from 1, `volume_ratio` is the enclosed volume
  /// over the original volume. Returns `false` to stop the contraction after this iteration (the
  /// surgery then runs on the mesh as contracted so far).
  bool contraction_iteration(std::size_t iteration, double volume_ratio);

  /// The surgery has done `fraction` (in [0, 1]) of its collapses.
  void surgery_progress(double fraction);

  /// Refinement stage `stage` (counted from 1) of `stages` starts; `name` says what it does.
  void refinement_stage(std::size_t stage, std::size_t stages, const char* name);
};
