// The manikin's skin in a given pose: the smooth union of its posed capsules
// (Quilez's polynomial smooth minimum), polygonised by marching tetrahedra
// directly in the posed configuration, with skinning weights that fall off
// with the distance to each bone's capsules (at most four per vertex).
#pragma once

#include <array>
#include <vector>

#include "body/manikin_model.h"
#include "body/marching_tetrahedra.h"
#include "body/skeleton_pose.h"

namespace seat {

struct ManikinMesh {
  std::vector<Eigen::Vector3d> positions;
  std::vector<std::array<uint32_t, 3>> triangles;
  static constexpr int kInfluences = 4;
  std::vector<std::array<int32_t, kInfluences>> joints;  // -1 = unused
  std::vector<std::array<double, kInfluences>> weights;  // sum 1
  double spacing = 0;                                    // grid spacing used
};

// Scratch arrays reused by every polygonisation of one manikin: allocating
// them afresh each pass costs more in page faults than the passes themselves.
struct SurfaceWorkspace {
  std::vector<float> samples;
  std::vector<uint32_t> edge_vertices;
  std::vector<uint32_t> piece_parent, piece_size, renumber;
  TriangleSoup soup;
};

// What a calibration pass needs of a polygonisation, measured in place.
struct SurfaceMeasure {
  size_t vertices;
  double volume;
};
SurfaceMeasure measure_manikin_surface(const ManikinModel& model, const SkeletonPosed& pose,
                                       double spacing, SurfaceWorkspace& work);

// Polygonises the posed model with grid spacing `spacing` (metres). Without
// weights (for calibration passes) the joints and weights stay empty.
enum class Weights { kWith, kWithout };
ManikinMesh build_manikin_mesh(const ManikinModel& model, const SkeletonPosed& pose, double spacing,
                               Weights weights, SurfaceWorkspace& work);

}  // namespace seat
