#include "paint/curve_export.h"

#include <cstdio>

namespace overcoat {

std::string strokesToObj(const Painting& painting, const std::string& source) {
  std::string out = "# OverCoat-VDB stroke centerlines (world units), one object per stroke\n# from " + source + "\n";
  char line[160];
  std::size_t next = 1;  // OBJ indices are 1-based and global
  for (const PaintingStroke& s : painting.strokes) {
    std::snprintf(line, sizeof line, "o stroke_%zu\n", s.seq);
    out += line;
    std::snprintf(line, sizeof line, "# proxy %s, tool %s, colour %.6g %.6g %.6g %.6g, width %.6g px\n",
                  s.proxy.c_str(), toolName(s.tool.tool), s.brush.color[0], s.brush.color[1], s.brush.color[2],
                  s.brush.color[3], s.brush.widthPixels);
    out += line;
    for (const Vec3& p : s.pointsWorld) {
      std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", p.x(), p.y(), p.z());
      out += line;
    }
    out += s.pointsWorld.size() == 1 ? "p" : "l";
    for (std::size_t i = 0; i < s.pointsWorld.size(); ++i) out += " " + std::to_string(next + i);
    out += "\n";
    next += s.pointsWorld.size();
  }
  return out;
}

nlohmann::json strokesToCurvesJson(const Painting& painting, const std::string& source) {
  nlohmann::json curves = nlohmann::json::array();
  for (const PaintingStroke& s : painting.strokes) {
    nlohmann::json points = nlohmann::json::array();
    for (const Vec3& p : s.pointsWorld) points.push_back({p.x(), p.y(), p.z()});
    nlohmann::json curve = {{"seq", s.seq},
                            {"proxy", s.proxy},
                            {"tool", toolName(s.tool.tool)},
                            {"brush", s.brush.shape},
                            {"color", s.brush.color},
                            {"points", points},
                            {"widths", s.widthWorld},
                            {"pressure", s.pressure}};
    if (!s.brush.tip.empty()) curve["tip"] = s.brush.tip;  // the image drawn instead of the shape
    curves.push_back(std::move(curve));
  }
  return {{"format", "overcoat-curves"}, {"version", 1}, {"source", source}, {"curves", curves}};
}

}  // namespace overcoat
