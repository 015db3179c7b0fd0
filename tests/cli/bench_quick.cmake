# `sosvr bench --quick` (ARGS, writing JSON_FILE), held to what it claims rather than its format: knobs that only
# save work leave every pixel as it was, the quality preset is no worse than the default, the default's PSNR is the
# one measured here, and each run has a time.
include(${CMAKE_CURRENT_LIST_DIR}/json_checks.cmake)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
run_json_command(json ${JSON_FILE} ${COMMAND} ${ARGS})

# The floor is measured before the first run and after each (floors_ms), and each run is set against the mean of
# the two either side of it: that is its floor_ms, and frame_over_floor is frame_ms over it.
json_indices(indices "${json}" runs)
json_indices(floor_indices "${json}" floors_ms)
list(LENGTH indices run_count)
list(LENGTH floor_indices floor_count)
math(EXPR expected_floors "${run_count} + 1")
expect(floor_count EQUAL expected_floors "${floor_count} floors measured for ${run_count} runs: one before the first and one after each")
foreach(i IN LISTS indices)
  json_get(name "${json}" runs ${i} name)
  json_get(psnr "${json}" runs ${i} psnr)
  json_get(ms "${json}" runs ${i} frame_ms)
  json_get(run_floor "${json}" runs ${i} floor_ms)
  json_get(over "${json}" runs ${i} frame_over_floor)
  math(EXPR after "${i} + 1")
  json_get(floor_before "${json}" floors_ms ${i})
  json_get(floor_after "${json}" floors_ms ${after})
  to_micro(before_micro ${floor_before})
  to_micro(after_micro ${floor_after})
  to_micro(run_floor_micro ${run_floor})
  math(EXPR off "(${before_micro} + ${after_micro}) / 2 - ${run_floor_micro}")
  expect(off GREATER -3 AND off LESS 3 "'${name}': its floor ${run_floor} ms is not the mean of ${floor_before} and ${floor_after}")
  to_micro(ms_micro ${ms})
  to_micro(over_micro ${over})
  math(EXPR over_off "${ms_micro} * 1000000 / ${run_floor_micro} - ${over_micro}")
  math(EXPR over_tolerance "${over_micro} / 10000 + 3")  # 1e-4: the millionths each figure was cut to
  expect(over_off GREATER -${over_tolerance} AND over_off LESS ${over_tolerance} "'${name}': frame_over_floor ${over} is not ${ms} ms over its floor ${run_floor} ms")
  string(MAKE_C_IDENTIFIER "${name}" key)
  set(psnr_${key} ${psnr})
  expect(ms GREATER 0 "'${name}' has no frame time (${ms} ms)")
endforeach()
foreach(run default packed_splat_targets no_closing_mask half_targets preset_quality)
  if(NOT DEFINED psnr_${run})
    message(FATAL_ERROR "bench ran no '${run}'")
  endif()
endforeach()
# Measured: 14.85 dB on llvmpipe, 14.84 on softpipe (a 40x48 eye of a 128x64 SOS against 2x2-supersampled truth: coarse,
# hence low); the bound, 0.5 dB below, is still above the fastest setting's 13.0 dB: a default that fell to its quality fails.
expect(psnr_default GREATER 14.35 "the default's PSNR is ${psnr_default} dB, measured 14.85")
# The closing mask only skips pixels the closing leaves as they are: the same PSNR, exactly. Packed splat targets
# blend in one RGBA32F target instead of two: the same to 0.01 dB (README; measured identical on llvmpipe and softpipe,
# 1.1e-5 dB apart in the clang sanitizer build with the optional extensions masked).
expect(psnr_no_closing_mask EQUAL psnr_default "without the closing mask: ${psnr_no_closing_mask} dB, the default ${psnr_default}")
expect_near(${psnr_packed_splat_targets} ${psnr_default} 0.01 "packed splat targets: ${psnr_packed_splat_targets} dB, the default ${psnr_default}: over 0.01 dB apart")
# Half-float targets keep 11 bits of distance: within 0.01 dB of the default (README).
expect_near(${psnr_half_targets} ${psnr_default} 0.01 "half targets: ${psnr_half_targets} dB, the default ${psnr_default}: over 0.01 dB apart")
expect(NOT psnr_preset_quality LESS psnr_default "the quality preset (${psnr_preset_quality} dB) is worse than the default (${psnr_default})")
