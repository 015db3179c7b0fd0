// `sosvr compare REF TEST`: two images scored the way view synthesis for immersive video is reported: PSNR per Y'CbCr
// plane and combined, SSIM, IV-PSNR, and for equirectangular panoramas (--erp) WS-PSNR and the IV-PSNR the reference
// software prints in its ERP mode. Images are read through OpenImageIO and converted to BT.709 limited range, or
// taken as raw planar 8-bit YUV (--yuv WxH).
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli_values.hpp"
#include "command.hpp"
#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/data/yuv_image.hpp"
#include "sosvr/core/metrics/metrics.hpp"
#include "sosvr/core/metrics/view_metrics.hpp"

namespace sosvr::app {

namespace {

struct CompareOptions {
  std::string reference, test;
  bool erp = false;
  std::string yuvSize;
  std::string yuvFormat = "yuv444p";
  std::string json;
};

YuvImage readYuv(const std::string& path, const CompareOptions& o) {
  if (o.yuvSize.empty()) return yuvFromDecoded(decodeImage(readFileBytes(path), path), path);
  const auto [w, h] = parseSize(o.yuvSize);
  return parseRawYuv(readFileBytes(path), w, h, parseYuvLayout(o.yuvFormat), path);
}

double lumaSsim(const YuvImage& a, const YuvImage& b) {
  std::vector<double> x(a.planes[0].size()), y(b.planes[0].size());
  for (size_t i = 0; i < x.size(); ++i) x[i] = a.planes[0][i] / 255.0;
  for (size_t i = 0; i < y.size(); ++i) y[i] = b.planes[0][i] / 255.0;
  return ssimOfPlanes(x, y, a.width, a.height);
}

int runCompare(const CompareOptions& o) {
  if (!o.json.empty()) requireWritableOutput(o.json);
  const YuvImage ref = readYuv(o.reference, o), test = readYuv(o.test, o);
  const PlaneScores psnr = planePsnr(ref, test);
  const double ssimY = lumaSsim(ref, test);
  const double iv = ivPsnr(ref, test);
  std::printf("%s vs %s (%dx%d)\n", o.reference.c_str(), o.test.c_str(), ref.width, ref.height);
  std::printf("PSNR Y:Cb:Cr   %.6f %.6f %.6f dB\nPSNR-YCbCr     %.6f dB\nSSIM (Y)       %.6f\nIV-PSNR        %.6f dB\n", psnr.y,
              psnr.cb, psnr.cr, psnr.combined(), ssimY, iv);
  nlohmann::json doc = {{"psnr_y", psnr.y}, {"psnr_u", psnr.cb}, {"psnr_v", psnr.cr}, {"psnr_yuv", psnr.combined()},
                        {"ssim", ssimY}, {"ivpsnr", iv}};
  if (o.erp) {
    const PlaneScores ws = wsPsnr(ref, test);
    const double ivErp = ivPsnr(ref, test, true);
    std::printf("WS-PSNR Y:Cb:Cr %.6f %.6f %.6f dB\nWS-PSNR-YCbCr  %.6f dB\nIV-PSNR (ERP)  %.6f dB\n", ws.y, ws.cb, ws.cr,
                ws.combined(), ivErp);
    doc.update({{"wspsnr_y", ws.y}, {"wspsnr_u", ws.cb}, {"wspsnr_v", ws.cr}, {"wspsnr_yuv", ws.combined()}, {"ivpsnr_erp", ivErp}});
  }
  if (!o.json.empty()) writeJsonFile(o.json, doc);
  return 0;
}

}  // namespace

Command addCompareCommand(CLI::App& parent) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* sub = parent.add_subcommand("compare", "Score a test image against a reference: PSNR per Y'CbCr plane, SSIM, IV-PSNR, WS-PSNR (--erp)");
  sub->add_option("reference", o->reference, "Reference image (any format OpenImageIO reads, or raw YUV with --yuv)")->required()->check(CLI::ExistingFile);
  sub->add_option("test", o->test, "Test image, the same size")->required()->check(CLI::ExistingFile);
  sub->add_flag("--erp", o->erp, "The images are equirectangular panoramas: add WS-PSNR and IV-PSNR's ERP mode");
  sub->add_option("--yuv", o->yuvSize, "Read both as one raw planar 8-bit YUV frame of this size WxH")->check(validatorFrom(parseSize, "WxH"));
  sub->add_option("--yuv-format", o->yuvFormat, "Raw YUV layout")->capture_default_str()->check(CLI::IsMember({"yuv444p", "yuv420p"}));
  sub->add_option("--json", o->json, "Also write the scores as JSON");
  return {sub, [o] { return runCompare(*o); }};
}

}  // namespace sosvr::app
