#pragma once
// The eye's stencil (EyeTargets::classes, STENCIL_INDEX8 at the eye's size), bit by bit: which pass raises each and
// which test it. Cleared to 0 once per eye (ClosingPass::clear).
//   bit 0     kFiniteClass          the closing's reduce: some hypothesis holds a distance (the merge's finite class;
//                                   0 is the far-field class)
//   bits 1-4  closingMaskBit(slot)  close_mask.frag: where slot's shared texel holds a distance, the reduce is drawn;
//                                   one bit per slot, so that none needs clearing between slots
//   bits 5-6  free
//   bit 7     kHiddenBit            HiddenAreaPass: the lens never shows the pixel; the closing and the merge leave
//                                   it alone and it is filled covered black
#include "sosvr/gles/gl.hpp"

namespace sosvr::gles {

inline constexpr GLint kFiniteClass = 1;
inline constexpr GLuint kHiddenBit = 0x80;
/// The merge's classes: the stencil's bits under this mask.
inline constexpr GLuint kClassBits = static_cast<GLuint>(kFiniteClass) | kHiddenBit;

/// The closing's mask bit for hypothesis slot `slot` (packed targets: slot −1 takes the first).
constexpr GLuint closingMaskBit(int slot) { return 0x2u << (slot < 0 ? 0 : slot); }
static_assert(closingMaskBit(0) > static_cast<GLuint>(kFiniteClass) && closingMaskBit(3) < kHiddenBit);

}  // namespace sosvr::gles
