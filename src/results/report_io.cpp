#include "tau4d/results/report_io.hpp"

#include <cstdlib>
#include <filesystem>

#include "json_util.hpp"
#include "tau4d/core/version.hpp"

#ifndef TAU4D_REPORT_BUNDLE_PATH
#define TAU4D_REPORT_BUNDLE_PATH "report/web/dist/report.js"
#endif

namespace tau4d {

using io::Json;

std::string report_bundle_path() {
  if (const char* env = std::getenv("TAU4D_REPORT_BUNDLE"); env != nullptr && *env != '\0')
    return env;
  return TAU4D_REPORT_BUNDLE_PATH;
}

namespace {

/// JSON text that is safe inside <script>: every '<' (which JSON allows only inside strings)
/// becomes \u003c, so no "</script>" and no "<!--" can change how the page parses.
std::string json_script_safe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (const char c : json) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

/// Text that is safe inside <script>: no "</" can close the element early.
std::string script_safe(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '<' && i + 1 < s.size() && s[i + 1] == '/') {
      out += "<\\/";
      ++i;
    } else {
      out += s[i];
    }
  }
  return out;
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

std::string report_html(const std::vector<ReportInput>& inputs, const std::string& bundle_js) {
  Json doc;
  Json list = Json::array();
  Json seeds = Json::array();
  for (const ReportInput& in : inputs) {
    Json data = io::parse_json(in.text, in.path);
    const io::Node root(data, "", in.path);
    if (!data.is_object()) root.fail("must be a tau4d plan, track, train-log or evaluation file");
    const std::string format = root.child("format").string();
    std::string kind;
    if (format == "tau4d.plan/1")
      kind = "plan";
    else if (format == "tau4d.track/1")
      kind = "track";
    else if (format == "tau4d.trainlog/1")
      kind = "trainlog";
    else if (format == "tau4d.eval/1")
      kind = "eval";
    else
      root.child("format").fail("\"" + format +
                                "\" is not a plan, track, train-log or evaluation format");
    if (data.contains("seed")) seeds.push_back(data["seed"]);
    list.push_back({{"kind", kind},
                    {"name", std::filesystem::path(in.path).filename().string()},
                    {"data", std::move(data)}});
  }
  doc["inputs"] = std::move(list);
  doc["provenance"] = {{"tau4d version", std::string(version())},
                       {"git revision", std::string(git_revision())},
                       {"seeds", seeds.empty() ? Json("—") : Json(seeds.dump())},
                       {"inputs", inputs.size()}};
  std::string title = "tau4d report";
  if (!inputs.empty())
    title += ": " + std::filesystem::path(inputs.front().path).filename().string();
  std::string html;
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
          html_escape(title) + "</title>\n";
  html += R"(<style>
body { font-family: system-ui, sans-serif; margin: 0 auto; max-width: 1000px; padding: 1em; color: #222; }
h1 { font-size: 1.5em; } h2 { font-size: 1.15em; border-bottom: 1px solid #ddd; padding-bottom: .2em; margin-top: 1.6em; }
figure { margin: 1em 0; } figcaption { font-size: .9em; color: #555; }
.timeline { display: flex; gap: .8em; align-items: center; margin: .5em 0; } #timeline { flex: 1; }
table { border-collapse: collapse; margin: 1em 0; font-size: .9em; } caption { text-align: left; font-weight: 600; margin-bottom: .3em; }
th, td { border: 1px solid #ccc; padding: .25em .6em; text-align: right; } th { background: #f4f4f4; }
dl { display: grid; grid-template-columns: max-content auto; gap: .2em 1em; } dt { font-weight: 600; } dd { margin: 0; }
</style>
</head>
<body>
<h1>)" + html_escape(title) +
          "</h1>\n<main id=\"main\"></main>\n";
  html += "<script type=\"application/json\" id=\"tau4d-data\">" + json_script_safe(doc.dump()) +
          "</script>\n";
  html += "<script>" + script_safe(bundle_js) + "</script>\n</body>\n</html>\n";
  return html;
}

}  // namespace tau4d
