// photic-render -o out.pdf: the format by extension, the page size by --dpi,
// usage errors (exit 2) that name the flag and write nothing.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli_fixture.h"
#include "output/output_support.h"

using photic::testing::mediaBox;

// Its own suite: a fixture class of one name must not span test files.
class PdfCli : public Cli {};

TEST_F(PdfCli, PdfAtTheGivenResolution) {
  const Outcome r = run(quote(asset("bunny.obj")) + " --size 512x384 -o x.pdf --dpi 300 -o x.svg --stats s.json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote x.pdf"), std::string::npos) << r.out;
  const std::string pdf = readFile(dir_ / "x.pdf");
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  const std::vector<double> box = mediaBox(pdf);
  ASSERT_EQ(box.size(), 4u);
  EXPECT_NEAR(box[2], 512 * 72 / 300.0, 1e-6);
  EXPECT_NEAR(box[3], 384 * 72 / 300.0, 1e-6);
  EXPECT_NE(readFile(dir_ / "s.json").find("\"pdf\""), std::string::npos);
  // Without --dpi: 96 pixels per inch, the SVG's CSS pixel.
  ASSERT_EQ(run(quote(asset("bunny.obj")) + " --size 512x384 -o y.PDF").code, 0);
  const std::vector<double> plain = mediaBox(readFile(dir_ / "y.PDF"));
  ASSERT_EQ(plain.size(), 4u);
  EXPECT_NEAR(plain[2], 384, 1e-6);
  EXPECT_NEAR(plain[3], 288, 1e-6);
}

TEST_F(PdfCli, BadDpiIsAUsageErrorNamingTheFlag) {
  for (const std::string value : {"0", "-300", "nan", "inf", "abc", ""}) {
    SCOPED_TRACE(value);
    expectOneLineError(run(quote(asset("bunny.obj")) + " -o x.pdf --dpi " + quote(value)), 2, {"--dpi"});
  }
  // A page larger than PDF readers open: 32768 px at 96 dpi is 341 in.
  expectOneLineError(run(quote(asset("bunny.obj")) + " --size 32768x32768 -o x.pdf"), 2, {"--dpi", "14400"});
  EXPECT_EQ(listing(), std::vector<std::string>{});
}

TEST_F(PdfCli, UnknownOutputExtensionIsAUsageError) {
  expectOneLineError(run(quote(asset("bunny.obj")) + " -o x.pdff"), 2, {"x.pdff", ".pdff", ".pdf"});
  expectOneLineError(run(quote(asset("bunny.obj")) + " --compare -o x.pdf"), 2, {"x.pdf", ".png only"});
  EXPECT_EQ(listing(), std::vector<std::string>{});
}

TEST_F(PdfCli, DpiWithoutAPdfWarns) {
  const Outcome r = run(quote(asset("bunny.obj")) + " --size 64x64 -o x.svg --dpi 300");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: --dpi"), std::string::npos) << r.err;
}
