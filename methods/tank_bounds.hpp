// The tank's extent, for the escape, wall-penetration and soil-wall checks: inner faces x = 0,
// x = width and y = 0 (the floor), and in 3-D also z = 0 and z = depth (the side walls); the top is
// open. Walls are wall_thickness thick (wall and dummy layers); a particle beyond the walls or
// above the top by more than margin has escaped.
#pragma once

namespace mpslab {

struct TankBounds {
  double width = 1.0;
  double height = 1.0;
  double wall_thickness = 0.0; // wall + dummy layers, m
  double margin = 0.5;         // beyond the walls or above the top by more than this: escaped
  double depth = 0.0;          // extent in z (3-D only)
};

} // namespace mpslab
