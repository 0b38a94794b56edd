#include "io/pattern_io.h"

#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace sb::io {
namespace {

std::vector<double> Pair(StrictMap& m, const std::string& key) {
  std::vector<double> v;
  m.Require(key, &v);
  if (v.size() != 2) m.Fail(m.Raw(key), key, "must be a pair [a, b]");
  return v;
}

PatternShape ParseShape(const YAML::Node& node, const std::string& file, const std::string& path,
                        bool team) {
  if (!node.IsMap()) {
    StrictMap(YAML::Node(YAML::NodeType::Map), file, "").Fail(node, path, "must be a mapping");
  }
  StrictMap m(node, file, path);
  PatternShape s;
  std::string kind = "rect";
  m.Get("shape", &kind);
  if (kind == "rect") {
    s.kind = ShapeKind::kRect;
    const std::vector<double> size = Pair(m, "size_m");
    s.length_m = size[0];
    s.width_m = size[1];
    m.Get("rotation_deg", &s.rotation_deg);
  } else if (kind == "circle") {
    s.kind = ShapeKind::kCircle;
    m.Require("diameter_m", &s.length_m);
    s.width_m = s.length_m;
  } else {
    m.Fail(m.Raw("shape"), "shape", "'" + kind + "' is not rect | circle");
  }
  const std::vector<double> off = Pair(m, "offset_m");
  s.offset = {off[0], off[1]};
  if (!team) m.Require("color", &s.color);
  m.Finish();
  return s;
}

}  // namespace

RobotPattern ParsePattern(const YAML::Node& root, const std::string& path) {
  StrictMap top(root, path);
  RobotPattern p;
  top.Require("name", &p.name);
  {
    StrictMap r = top.Child("robot");
    r.Get("size_m", &p.robot_size_m);
    p.robot_height_m = p.robot_size_m;
    r.Get("height_m", &p.robot_height_m);
    r.Finish();
  }
  top.Get("ball_diameter_m", &p.ball_diameter_m);
  if (!top.Has("team")) top.Fail(root, "team", "is missing");
  p.team = ParseShape(top.Raw("team"), path, "team", true);
  if (!top.Has("ids")) top.Fail(root, "ids", "is missing");
  const YAML::Node ids = top.Raw("ids");
  StrictMap idmap(ids, path, "ids");
  if (!ids.IsMap()) top.Fail(ids, "ids", "must map each id 0, 1, 2 to a list of shapes");
  for (int id = 0; id < kRobotsPerTeam; ++id) {
    const std::string key = std::to_string(id);
    if (!idmap.Has(key)) idmap.Fail(ids, key, "is missing (ids 0, 1 and 2 are needed)");
    const YAML::Node list = idmap.Raw(key);
    if (!list.IsSequence()) idmap.Fail(list, key, "must be a list of shapes");
    auto& shapes = p.ids[static_cast<size_t>(id)];
    shapes.clear();
    for (std::size_t k = 0; k < list.size(); ++k) {
      shapes.push_back(
          ParseShape(list[k], path, "ids." + key + "[" + std::to_string(k) + "]", false));
    }
  }
  idmap.Finish();
  top.Finish();
  try {
    p.Validate();
  } catch (const std::invalid_argument& e) {
    // e names the field ("ids.1[0].offset_m: ..."): point at that shape's line.
    const std::string what = e.what();
    YAML::Node at = root;
    const std::string field = what.substr(0, what.find(':'));
    if (field.rfind("ids.", 0) == 0 && field.size() > 4) {
      const YAML::Node list = ids[field.substr(4, 1)];
      at = list ? list : ids;
      const size_t lb = field.find('[');
      if (list && lb != std::string::npos) {
        const std::size_t k = std::stoul(field.substr(lb + 1));
        if (k < list.size()) at = list[k];
      }
    } else if (field.rfind("team", 0) == 0) {
      at = root["team"];
    } else if (field == "ids") {
      at = ids;
    }
    throw ConfigError(At(path, at.Mark()) + ": pattern " + p.name + ": " + what);
  }
  return p;
}

RobotPattern LoadPattern(const std::string& path) { return ParsePattern(LoadYamlFile(path), path); }

std::string PatternToYaml(const RobotPattern& p) {
  std::ostringstream out;
  out << std::setprecision(17);
  const auto shape = [&](const PatternShape& s, bool team) {
    out << "{shape: " << (s.kind == ShapeKind::kRect ? "rect" : "circle") << ", ";
    if (s.kind == ShapeKind::kRect) {
      out << "size_m: [" << s.length_m << ", " << s.width_m << "], ";
      if (s.rotation_deg != 0) out << "rotation_deg: " << s.rotation_deg << ", ";
    } else {
      out << "diameter_m: " << s.length_m << ", ";
    }
    out << "offset_m: [" << s.offset.x << ", " << s.offset.y << "]";
    if (!team) out << ", color: " << s.color;
    out << "}";
  };
  out << "name: " << p.name << "\n";
  out << "robot: {size_m: " << p.robot_size_m << ", height_m: " << p.robot_height_m << "}\n";
  out << "ball_diameter_m: " << p.ball_diameter_m << "\n";
  out << "team: ";
  shape(p.team, true);
  out << "\nids:\n";
  for (int id = 0; id < kRobotsPerTeam; ++id) {
    out << "  " << id << ": [";
    const auto& shapes = p.ids[static_cast<size_t>(id)];
    for (std::size_t k = 0; k < shapes.size(); ++k) {
      if (k) out << ", ";
      shape(shapes[k], false);
    }
    out << "]\n";
  }
  return out.str();
}

}  // namespace sb::io
