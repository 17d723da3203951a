// SPDX-License-Identifier: GPL-3.0-or-later
// The OFF text of the suite's real meshes (Data/suite/, Data/cow_bull/cow.off), compiled in by
// Core/Evaluation/CMakeLists.txt. Private to the Core library.
#ifndef densecorr_SuiteMeshes_h
#define densecorr_SuiteMeshes_h

namespace densecorr::suitemeshes
{

/// CGAL's blobby.off: genus 0, 2027 vertices.
extern const char* const blobby;
/// CGAL's eight.off: genus 2, 315 vertices.
extern const char* const eight;
/// CGAL's cow.off (Data/cow_bull/): genus 0, 2904 vertices.
extern const char* const cow;

} // namespace densecorr::suitemeshes

#endif
