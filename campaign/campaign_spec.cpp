#include "campaign/campaign_spec.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "campaign/flight_metrics.h"
#include "campaign/run_documents.h"
#include "common/config_node.h"

namespace evtol::campaign {
namespace {

namespace fs = std::filesystem;

KeyPath read_path(const ConfigNode& n) {
  try {
    return KeyPath::parse(n.as_string());
  } catch (const std::invalid_argument& e) {
    n.fail(e.what());
  }
}

std::string file_key(MapReader& m, const std::string& key, const std::string& base) {
  const ConfigNode n = m.required(key);
  const std::string path = (fs::path(base) / n.as_string()).lexically_normal().string();
  if (!fs::exists(path)) n.fail("no such file: " + path);
  return path;
}

void read_dispersion(const ConfigNode& e, CampaignSpec& spec, std::vector<ConfigNode>& where) {
  MapReader d(e);
  if (const auto cg = d.optional("cg_shift_body_m")) {
    MapReader axes(*cg);
    const char* names[] = {"x", "y", "z"};
    const Dispersion::Target targets[] = {Dispersion::Target::kCgShiftX, Dispersion::Target::kCgShiftY,
                                          Dispersion::Target::kCgShiftZ};
    bool any = false;
    for (int i = 0; i < 3; ++i) {
      if (const auto axis = axes.optional(names[i])) {
        MapReader a(*axis);
        Dispersion disp;
        disp.target = targets[i];
        disp.distribution = read_distribution(a);
        if (!disp.distribution.numeric()) axis->fail("a centre-of-gravity shift is a number in m");
        a.finish();
        disp.column = std::string("cg_shift_body_m.") + names[i];
        spec.dispersions.push_back(disp);
        where.push_back(*axis);
        any = true;
      }
    }
    axes.finish();  // an unknown axis first: it says which key
    if (!any) cg->fail("expected one or more of x, y, z (body axes, m), each with a distribution");
    d.finish();
    return;
  }
  Dispersion disp;
  const ConfigNode p = d.required("path");
  disp.path = read_path(p);
  disp.column = disp.path->text();
  disp.distribution = read_distribution(d);
  if (const auto a = d.optional("apply")) {
    const std::string how = d.choice("apply", {"set", "add", "scale"});
    disp.apply = how == "set" ? Dispersion::Apply::kSet : how == "add" ? Dispersion::Apply::kAdd : Dispersion::Apply::kScale;
    if (disp.apply != Dispersion::Apply::kSet && !disp.distribution.numeric()) {
      a->fail("add and scale need a distribution of numbers");
    }
  }
  d.finish();
  spec.dispersions.push_back(disp);
  where.push_back(p);
}

// Each `set` entry applies and each dispersion's value is there, a scalar (a number where
// it is added to or scaled), on the documents as the campaign's files are now.
void check_against_documents(const CampaignSpec& spec, const std::vector<ConfigNode>& set_where,
                             const std::vector<ConfigNode>& disp_where) {
  RunDocuments docs(spec);
  for (std::size_t i = 0; i < spec.set.size(); ++i) {
    try {
      docs.apply(spec.set[i]);
    } catch (const KeyPathError& e) {
      set_where[i].fail(e.what());
    }
  }
  for (std::size_t i = 0; i < spec.dispersions.size(); ++i) {
    const Dispersion& d = spec.dispersions[i];
    if (d.target != Dispersion::Target::kPath) continue;
    YAML::Node n;
    try {
      n = find(docs.get(d.path->document()), *d.path);
    } catch (const KeyPathError& e) {
      const bool has_file = d.path->document() == "scenario" || d.path->document() == "mission" ||
                            docs.loaded(d.path->document());
      disp_where[i].fail(std::string(e.what()) + (has_file ? " in " + docs.file(d.path->document()) : std::string()));
    }
    if (!n.IsScalar()) {
      disp_where[i].fail("'" + d.path->text() + "' in " + docs.file(d.path->document()) +
                         " is a map or list; a dispersion sets one value (name an element, e.g. [0])");
    }
    if (d.apply != Dispersion::Apply::kSet) {
      const ConfigNode v = ConfigNode::from_node(n, docs.file(d.path->document()));
      try {
        (void)v.as_double();
      } catch (const ConfigError&) {
        disp_where[i].fail("'" + d.path->text() + "' is '" + n.as<std::string>() + "' in " +
                           docs.file(d.path->document()) + "; add and scale need a number there");
      }
    }
  }
}

}  // namespace

CampaignSpec parse_campaign(const std::string& text, const std::string& file_label) {
  const ConfigNode root = ConfigNode::from_string(text, file_label);
  const std::string base = fs::path(file_label).parent_path().string();
  MapReader top(root);
  MapReader m(top.required("campaign"));
  CampaignSpec spec;
  spec.file = file_label;
  spec.text = text;
  spec.name = m.required_string("name");
  for (const char c : spec.name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) {
      m.required("name").fail("letters, digits, '_' and '-' only (it names the output folder)");
    }
  }
  spec.scenario_file = file_key(m, "scenario", base);
  spec.controller_file = file_key(m, "controller", base);
  spec.mission_file = file_key(m, "mission", base);
  spec.runs = m.positive_int("runs");
  {
    const ConfigNode s = m.required("seed");
    const int seed = s.as_int();
    if (seed < 0) s.fail("must be >= 0");
    spec.seed = static_cast<std::uint64_t>(seed);
  }
  spec.max_s = m.positive("max_s");
  std::vector<ConfigNode> set_where, disp_where;
  if (const auto set = m.optional("set")) {
    if (!set->is_map()) set->fail("expected a map of key path: value (null removes the key)");
    for (const auto& kv : set->raw()) {
      const ConfigNode key = set->child(kv.first.as<std::string>());
      FixedValue f{[&] {
                     try {
                       return KeyPath::parse(kv.first.as<std::string>());
                     } catch (const std::invalid_argument& e) {
                       key.fail(e.what());
                     }
                   }(),
                   kv.second.IsNull(), ""};
      if (!f.remove) {
        YAML::Emitter out;
        out << kv.second;
        f.yaml = out.c_str();
      }
      spec.set.push_back(f);
      set_where.push_back(key);
    }
  }
  if (const auto ds = m.optional("dispersions")) {
    if (!ds->is_sequence()) ds->fail("expected a list of dispersions");
    for (const ConfigNode& e : ds->elements()) read_dispersion(e, spec, disp_where);
  }
  {
    std::set<std::string> columns;
    for (std::size_t i = 0; i < spec.dispersions.size(); ++i) {
      if (!columns.insert(spec.dispersions[i].column).second) {
        disp_where[i].fail("'" + spec.dispersions[i].column + "' is dispersed twice");
      }
    }
  }
  if (const auto cs = m.optional("criteria")) {
    if (!cs->is_map()) cs->fail("expected a map of metric: {min, max}");
    for (const auto& kv : cs->raw()) {
      const std::string name = kv.first.as<std::string>();
      const ConfigNode c = cs->child(name);
      Criterion k;
      k.metric = name;
      const int index = metric_index(name);
      if (index < 0) {
        std::string known;
        for (const auto& d : metric_definitions()) known += known.empty() ? d.name : std::string(", ") + d.name;
        c.fail("unknown metric '" + name + "', expected one of {" + known + "}");
      }
      k.metric_index = static_cast<std::size_t>(index);
      MapReader r(c);
      const auto lo = r.optional("min"), hi = r.optional("max");
      if (!lo && !hi) c.fail("expected a limit: {min: A}, {max: B} or both");
      if (lo) k.min = lo->as_double();
      if (hi) k.max = hi->as_double();
      if (lo && hi && !(k.max >= k.min)) r.required("max").fail("must be >= min");
      r.finish();
      spec.criteria.push_back(k);
    }
  }
  m.finish();
  top.finish();
  check_against_documents(spec, set_where, disp_where);
  return spec;
}

CampaignSpec load_campaign_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  return parse_campaign(text.str(), path);
}

}  // namespace evtol::campaign
