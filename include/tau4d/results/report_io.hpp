#pragma once
/// The self-contained HTML report: every input file's JSON embedded in the page, the web part's
/// bundle (three.js and the figures, built by esbuild from report/web) inlined; no network, no
/// sibling files.
#include <string>
#include <vector>

namespace tau4d {

struct ReportInput {
  std::string path;  ///< the file it came from (named in the page)
  std::string text;  ///< its JSON text
};

/// Where the bundle is: $TAU4D_REPORT_BUNDLE, else the build's report/web/dist/report.js.
std::string report_bundle_path();

/// The HTML page. Each input must be a tau4d plan, track, train-log or evaluation file
/// (InputError naming the file otherwise). `bundle_js` is the web part's script.
std::string report_html(const std::vector<ReportInput>& inputs, const std::string& bundle_js);

}  // namespace tau4d
