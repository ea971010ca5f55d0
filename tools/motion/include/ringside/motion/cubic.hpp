// CUBICSPLINE key fitting for simplify --cubic (docs/simplify.md, "Cubic keys").
//
// A track is reduced greedily, like the LINEAR reduction (simplify.hpp): from each kept key, the
// longest run of source samples that one glTF Hermite segment covers within the track's tolerance.
// glTF gives every key its own in- and out-tangent, so each segment's two tangents (the start key's
// out-tangent, the end key's in-tangent) are free of its neighbours: they are fitted by least
// squares to the segment's source samples (with the key values fixed at the source's), refined by
// reweighting the worst samples (up to eight passes), and the result is checked against every
// source sample, as the LINEAR reduction checks its segments. Rotations are fitted on sign-continuous quaternion
// components and checked after normalization, as glTF samples them.
#pragma once

#include "ringside/core/error.hpp"
#include "ringside/mocap/take.hpp"

namespace ringside::pipeline {

// `track` (LINEAR, every source sample a key) as CUBICSPLINE keys within `tolerance`: radians of
// rotation (shortest arc) or metres. Keys are source keys; values and tangents are stored as
// `storage`: float32, or for rotations normalized int16 (tangents then lie in [-1, 1] per second;
// the rounding and that range are inside the check). A track that one key holds within the
// tolerance comes back LINEAR with that key. Errors: no keys, value counts that do not match the
// keys, key times not increasing, non-finite values, a tolerance that is not a positive number, a
// track that is already CUBICSPLINE, int8 or int16 translations (usage), or int16 that cannot hold
// the track within the tolerance (bad input: fall back to float32).
Result<Track> fit_cubic_track(const Track& track, double tolerance, Storage storage = Storage::Float32);

// Bytes of a CUBICSPLINE track's accessors: key times and three vectors per key.
double cubic_track_bytes(const Track& track);

}  // namespace ringside::pipeline
