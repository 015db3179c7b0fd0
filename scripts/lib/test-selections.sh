# The test selections that CI's stages, their scripts and scripts/check-readme-counts.sh share (sourced, POSIX sh):
# one place, so that a stage and the figure the README gives for it cannot drift apart.

# Left out of the softpipe run, by name: the OpenXR sessions, which Monado cannot create on softpipe (its GLES client
# compositor imports swapchain images through GL_EXT_memory_object_fd or EGL_EXT_image_dma_buf_import, and softpipe
# has neither: docs/portability.md, divergence 5). The xr tests that need no session run.
SOFTPIPE_EXCLUDED='^OpenXr\.(SessionReachesFocusedSubmitsFramesAndEndsCleanlyOnRequest|ViewsFollowTheSimulatedHeadsRotation'
SOFTPIPE_EXCLUDED="$SOFTPIPE_EXCLUDED|ViewsTranslateWithTheSimulatedHeadFromTheSosCentre|RecordedViewEqualsRenderAtTheSamePoseAndFov"
SOFTPIPE_EXCLUDED="$SOFTPIPE_EXCLUDED|SrgbSwapchainKeepsAKnownGreyLevel|InterruptEndsTheSessionAndLeavesNothing)$"

# The GL tests that run under qemu in the arm64 stage (with every CPU test): those that hold arm64 llvmpipe's shaders
# and limits to the double-precision CPU reference and to what the renderer requires, `sosvr selftest`, and
# sosvr-bench-gl (the program to copy onto a headset) listing its EGL devices and running a small sweep.
ARM64_GL_TESTS='^(Profiles/GlslGeometry\.|SosRenderer\.MatchesTheCpuReferenceForEveryKnob$|SosRenderer\.BackgroundHoleFillMatchesTheCpuReference$'
ARM64_GL_TESTS="$ARM64_GL_TESTS|Supersampling\\.MatchesTheCpuReferenceReduced$|Capabilities\\.|HeadlessContext\\.|cli\\.probe$|cli\\.selftest$|cli\\.bench_gl_lists_devices$|cli\\.bench_gl_runs$)"
