#pragma once
// Plausibility bounds shared by the readers of motion, body and trajectory files. A
// value beyond them is not a measurement of a person (a finite 1e308 in a BVH file would
// overflow to infinity once converted to float): the reader refuses it, naming the file
// and line, rather than let it reach the computations.

namespace egoreach {

// Positions, offsets and translations, metres, in any frame: |value| <= 1 km.
inline constexpr double kMaxInputCoordinateM = 1000.0;

}  // namespace egoreach
