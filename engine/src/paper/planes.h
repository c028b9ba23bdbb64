// paper/planes.h — the candidate transformation planes (the paper's 3.3 and 3.5).
//
// A transformation plane is given by its unit normal u; only its direction
// matters (u and −u are the same plane). The paper tests "the three basic
// planes and some other ones obtained by rotating the basic planes" without
// listing them (Table 1 uses 3, 9 and 12). The sets here are nested:
//   3  planes: YOZ (u = x), XOZ (u = y), XOY (u = z);
//   9  planes: the 3, plus each basic plane turned by ±45° about the next
//              coordinate axis in the cycle x→y→z→x lying in it — the 6 planes
//              whose normals are the face diagonals (1,±1,0)/√2, (0,1,±1)/√2,
//              (±1,0,1)/√2;
//   12 planes: the 9, plus each basic plane turned by 45° about one of its
//              axes and then 45° about the other (normals (½, −½√2, ½) and
//              its two cyclic permutations).
#pragma once

#include "morph/morph.h"

namespace morph {

// Plane, candidatePlanes and parsePlane are declared in morph/morph.h.

}  // namespace morph
