#!/bin/sh
# The portability target of docs/portability.md, measured: `sosvr render` of every built-in scene at 128x128 from
# five poses inside the viewing volume on llvmpipe and on softpipe; per view the two hole fractions and the PSNR of
# softpipe's image against llvmpipe's. Usage: tools/driver-probes/compare-drivers.sh SOSVR OUT_DIR
set -eu
sosvr=$1
out=$2
mkdir -p "$out"
# Five poses inside the viewing volume (|x|, |z| <= 0.15 m, |y| <= 0.08 m), turned and tilted.
poses="0.05,0.02,-0.03,0,0,0,1 -0.12,0.05,0.08,0,0.3826834,0,0.9238795 0.1,-0.06,0.1,0.1305262,0,0,0.9914449
-0.05,0.07,-0.12,0,-0.7071068,0,0.7071068 0.14,0,-0.05,0.0616284,0.7044160,-0.0616284,0.7044160"
printf '%-9s %-5s %12s %12s %10s\n' scene pose llvmpipe softpipe PSNR
for scene in $("$sosvr" make-scene --list | awk '{print $1}'); do
  i=0
  for pose in $poses; do
    i=$((i + 1))
    for driver in llvmpipe softpipe; do
      GALLIUM_DRIVER=$driver "$sosvr" render --scene "$scene" --scene-size 512x256 --pose "$pose" --eye left --size 128x128 \
        --out "$out/${scene}_${i}_$driver.png" > "$out/${scene}_${i}_$driver.log" 2>&1
    done
    holes() { sed -n 's/.*mean holes \([0-9.]*\)%.*/\1/p' "$out/${scene}_${i}_$1.log"; }
    psnr=$("$sosvr" compare "$out/${scene}_${i}_llvmpipe.png" "$out/${scene}_${i}_softpipe.png" | sed -n 's/^PSNR-YCbCr *\([0-9.inf]*\) dB/\1/p')
    printf '%-9s %-5s %11s%% %11s%% %7s dB\n' "$scene" "$i" "$(holes llvmpipe)" "$(holes softpipe)" "$psnr"
  done
done
