// The smooth-borders option on a finished decomposition (docs/algorithm.md
// §6.9): core/smooth straightens the borders inside the faces
// next to them; this file carries the result over to the refined mesh (labels,
// input-triangle map, the loops with the new vertices on their split edges,
// the cuts read off again) and certifies it again (core/verify, §7). A result
// the certificate rejects is never returned: the unsmoothed one is kept, with a
// warning.
#pragma once

#include "decompose/decompose.h"

namespace toricut {

// `r`: a certified result of decompose(). Replaces its mesh, labels,
// inputTriangle, loops, cuts, certificate and parts by the smoothed ones when
// the certificate accepts them; otherwise leaves them and adds a warning.
// Adds the time spent to r.timings.decomp and r.timings.verify.
void smoothDecomposition(DecomposeResult& r);

}  // namespace toricut
