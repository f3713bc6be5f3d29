#pragma once
// The thread as a tube swept along its Bezier segments (Jourdes 2022, eq. 7-8), coloured per
// vertex by its tension (section 3.5). Pure geometry: no GL, testable on its own.

#include <cstdint>
#include <vector>

#include "app/render/color_cues.h"
#include "app/render/snapshot.h"

namespace app {

// The vertex shader places a vertex at centre + normal * max(radius, minimum pixel radius), so
// that a thin thread stays visible at any zoom.
struct TubeVertex {
  float centre[3];
  float normal[3];
  float color[3];
  float radius;  ///< [m]
};

struct TubeSettings {
  int samplesPerSegment = 8;
  int sides = 10;
  bool tensionCue = true;
};

// Tension at parameter u of segment i, linear between the segment's value at its middle and
// the mean with the neighbour at its ends: continuous along the thread, exact at mid-segments.
double sampleTension(const ThreadView& thread, int segment, double u);

// Appends the tube of one thread (with round end caps) to the vertex and index arrays.
void appendTube(const ThreadView& thread, const ColorCues& cues, const TubeSettings& settings,
                std::vector<TubeVertex>& vertices, std::vector<std::uint32_t>& indices);

}  // namespace app
