#pragma once
// The fixed-function state a pass changes, named where it starts and put back when it ends. Between passes GL holds
// sosvr's resting state: no stencil, depth or blend test; every colour, depth and stencil bit writable; the stencil
// test ALWAYS 0 with KEEP, the depth test LESS, blending ONE, ZERO, ADD. A pass then depends on no pass before it, and
// a scope put back on any exit (an exception included) cannot leave the next one a mask it does not expect.
#include <string>

namespace sosvr::gles {

enum class PassState : unsigned {
  Stencil = 1u << 0,    ///< the stencil test, its function, operations and write mask
  Depth = 1u << 1,      ///< the depth test, its function and write mask
  ColorMask = 1u << 2,  ///< which colour channels are written
  Blend = 1u << 3,      ///< blending, its function and equation
};
constexpr PassState operator|(PassState a, PassState b) { return static_cast<PassState>(static_cast<unsigned>(a) | static_cast<unsigned>(b)); }
constexpr bool has(PassState set, PassState one) { return (static_cast<unsigned>(set) & static_cast<unsigned>(one)) != 0; }

class ScopedPassState {
 public:
  /// The pass changes `changes` from here on; they go back to rest when the scope ends.
  explicit ScopedPassState(PassState changes) : changes_(changes) {}
  ~ScopedPassState();
  ScopedPassState(const ScopedPassState&) = delete;
  ScopedPassState& operator=(const ScopedPassState&) = delete;

 private:
  PassState changes_;
};

/// Where GL's state differs from the resting state now, as "GL_STENCIL_TEST enabled" (empty when it rests): the
/// check a test makes after the passes.
std::string restingStateDifference();

}  // namespace sosvr::gles
