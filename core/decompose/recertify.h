// A finished decomposition carried over to another mesh of the same surface
// (borders smoothed, docs/algorithm.md §6.9; refinement taken back, §6.6): its
// cuts read off the labels again, the certificate run again (core/verify, §7),
// and the new result taken over only when the certificate accepts it.
#pragma once

#include <string>

#include "decompose/decompose.h"

namespace toricut {

// s.cuts and s.cutClosed from s.mesh and s.labels, as decompose() reads them.
// False (with `why`) when s.mesh cannot be prepared.
bool readCuts(DecomposeResult& s, std::string& why);

// The certificate of s: its labels, cuts, Algorithm 1's cycles and terminals.
Certificate certifyResult(const DecomposeResult& s);

// r takes s's mesh, labels, inputTriangle and loops.
void takeMesh(DecomposeResult& r, DecomposeResult&& s);

// r takes s's mesh, labels, inputTriangle, loops, cuts and `cert` (and the parts it lists).
void adoptResult(DecomposeResult& r, DecomposeResult&& s, const Certificate& cert);

}  // namespace toricut
