// ros2/tau4d_msgs against the fleet's IDL: the .msg files, mapped to DDS types as rosidl maps them
// (rmw_cyclonedds: pkg/msg/Name → pkg::msg::dds_::Name_), must give exactly idl/tau4d_msgs.idl's
// structs, member for member; and the package is one colcon builds as an interface package.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace tau4d {
namespace {

namespace fs = std::filesystem;
using Members = std::vector<std::pair<std::string, std::string>>;  // (type, name)

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const fs::path kSource = TAU4D_SOURCE_DIR;

/// A .msg file's fields as IDL members: rosidl's mapping of the primitive types, fixed arrays
/// T[N] → T name[N], unbounded T[] → sequence<T>, and pkg/Name → pkg::msg::dds_::Name_.
Members msg_members(const fs::path& p) {
  static const std::map<std::string, std::string> primitive = {{"bool", "boolean"},
                                                               {"byte", "octet"},
                                                               {"char", "octet"},
                                                               {"float32", "float"},
                                                               {"float64", "double"},
                                                               {"int8", "int8"},
                                                               {"uint8", "octet"},
                                                               {"int16", "short"},
                                                               {"uint16", "unsigned short"},
                                                               {"int32", "long"},
                                                               {"uint32", "unsigned long"},
                                                               {"int64", "long long"},
                                                               {"uint64", "unsigned long long"},
                                                               {"string", "string"}};
  Members out;
  std::istringstream in(read_text(p));
  const std::regex field(R"(^\s*([A-Za-z0-9_/]+)(\[(\d*)\])?\s+([a-z][a-z0-9_]*)\s*(#.*)?$)");
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (line.find_first_not_of(" \t") == std::string::npos || line[0] == '#') continue;
    EXPECT_TRUE(std::regex_match(line, m, field)) << p << ": " << line;
    std::string type = m[1];
    if (primitive.count(type) != 0) {
      type = primitive.at(type);
    } else {
      const auto slash = type.find('/');
      type = type.substr(0, slash) + "::msg::dds_::" + type.substr(slash + 1) + "_";
    }
    std::string name = m[4];
    if (m[2].matched && m[3].length() == 0) type = "sequence<" + type + ">";
    if (m[2].matched && m[3].length() > 0) name += "[" + m[3].str() + "]";
    out.emplace_back(type, name);
  }
  return out;
}

/// The members of struct `name` in an IDL file (comments dropped).
Members idl_members(const std::string& idl, const std::string& name) {
  const std::string text = std::regex_replace(idl, std::regex("//[^\n]*"), "");
  const auto at = text.find("struct " + name + " {");
  EXPECT_NE(at, std::string::npos) << name;
  if (at == std::string::npos) return {};
  const auto body = text.substr(at, text.find("};", at) - at);
  Members out;
  const std::regex member(R"(\s*([A-Za-z_:<> ]+?)\s+([a-z][a-z0-9_]*(\[\d+\])?);)");
  for (std::sregex_iterator
           i(body.begin() + static_cast<long>(body.find('{') + 1), body.end(), member),
       end;
       i != end; ++i)
    out.emplace_back((*i)[1], (*i)[2]);
  return out;
}

TEST(Ros2Messages, TheMsgFilesGenerateTheFleetsIdl) {
  const std::string idl = read_text(kSource / "idl/tau4d_msgs.idl");
  const fs::path msg = kSource / "ros2/tau4d_msgs/msg";
  for (const std::string name : {"UavState", "Clock"}) {
    SCOPED_TRACE(name);
    const Members from_msg = msg_members(msg / (name + ".msg"));
    EXPECT_GE(from_msg.size(), 5u);
    EXPECT_EQ(from_msg, idl_members(idl, name + "_"));
  }
  // builtin_interfaces/Time as ROS 2 publishes it: int32 sec, uint32 nanosec.
  EXPECT_EQ(idl_members(idl, "Time_"), (Members{{"long", "sec"}, {"unsigned long", "nanosec"}}));
}

TEST(Ros2Messages, ThePackageIsAnInterfacePackage) {
  const fs::path pkg = kSource / "ros2/tau4d_msgs";
  const std::string xml = read_text(pkg / "package.xml");
  EXPECT_NE(xml.find("<package format=\"3\">"), std::string::npos);
  EXPECT_NE(xml.find("<name>tau4d_msgs</name>"), std::string::npos);
  EXPECT_NE(xml.find("<buildtool_depend>rosidl_default_generators</buildtool_depend>"),
            std::string::npos);
  EXPECT_NE(xml.find("<depend>builtin_interfaces</depend>"), std::string::npos);
  EXPECT_NE(xml.find("<member_of_group>rosidl_interface_packages</member_of_group>"),
            std::string::npos);
  const std::string cmake = read_text(pkg / "CMakeLists.txt");
  EXPECT_NE(cmake.find("project(tau4d_msgs)"), std::string::npos);
  const std::regex generate(
      R"(rosidl_generate_interfaces\(\$\{PROJECT_NAME\}\s+"msg/UavState.msg"\s+"msg/Clock.msg"\s+DEPENDENCIES builtin_interfaces\))");
  EXPECT_TRUE(std::regex_search(cmake, generate)) << cmake;
}

}  // namespace
}  // namespace tau4d
