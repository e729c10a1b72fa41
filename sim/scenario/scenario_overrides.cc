// --set overrides (sim/scenario/scenario_overrides.h): parsed from
// "path=value", written into the YAML tree before the schema reads it, and
// named in the message of an error they caused.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <optional>
#include <system_error>

#include <herdbench/sim/scenario/scenario_field.h>
#include <herdbench/sim/scenario/scenario_overrides.h>
#include <herdbench/sim/scenario/yaml_document.h>
#include <herdbench/sim/text/text_safety.h>

namespace herdbench {
namespace {

using scenario_reading::JoinPath;
using scenario_reading::LoadDocument;
using scenario_reading::Quote;

constexpr std::size_t kMaxOverrideBytes =
    64u << 10;  // one --set value (docs/scenarios.md)

std::vector<std::string> SplitPath(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (true) {
    const std::size_t dot = path.find('.', begin);
    parts.push_back(path.substr(
        begin, dot == std::string::npos ? std::string::npos : dot - begin));
    if (dot == std::string::npos) return parts;
    begin = dot + 1;
  }
}

std::optional<std::size_t> ParseIndex(const std::string& text) {
  std::size_t value = 0;
  const auto [ptr, ec] =
      std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size() || text.empty())
    return std::nullopt;
  return value;
}

std::string SetText(const ScenarioOverride& o) {
  return "--set " + Excerpt(o.path, 80) + "=" + Quote(o.value);
}

YAML::Node LoadOverrideValue(const ScenarioOverride& o) {
  if (o.value.size() > kMaxOverrideBytes) {
    throw ScenarioError("--set", o.path,
                        "the value has " + std::to_string(o.value.size()) +
                            " bytes; a --set value may have at most " +
                            std::to_string(kMaxOverrideBytes));
  }
  try {
    // The same guard as for files: one document, no parser loop.
    return LoadDocument(o.value, "--set");
  } catch (const ScenarioError& e) {
    throw ScenarioError(
        "--set", o.path,
        "the value '" + Quote(o.value) + "' is not valid YAML: " + e.message());
  }
}

/// `container` (a map or a list) rebuilt as a new node whose slot `part`
/// (list: `index`) holds `child`; every other entry is the same node as in
/// `container`. A map without the key gets it appended. Nothing of
/// `container` is written to: a node an alias shares (`*h0`) stays as the
/// file wrote it, so an override changes exactly the element it names.
YAML::Node WithChild(const YAML::Node& container, const std::string& part,
                     std::optional<std::size_t> index,
                     const YAML::Node& child) {
  if (container.IsSequence()) {
    YAML::Node out(YAML::NodeType::Sequence);
    std::size_t k = 0;
    for (auto it = container.begin(); it != container.end(); ++it, ++k) {
      const YAML::Node element = *it;
      out.push_back(index && k == *index ? child : element);
    }
    out.SetTag(container.Tag());
    return out;
  }
  YAML::Node out(YAML::NodeType::Map);
  bool replaced = false;
  for (auto it = container.begin(); it != container.end(); ++it) {
    const bool match =
        !replaced && it->first.IsScalar() && it->first.Scalar() == part;
    // force_insert keeps a key given twice twice, so the schema still
    // reports it.
    out.force_insert(it->first, match ? child : it->second);
    replaced = replaced || match;
  }
  if (!replaced) out.force_insert(part, child);
  out.SetTag(container.Tag());
  return out;
}

/// Writes one override into the tree. List indices must exist; missing map
/// keys are created (validation then rejects names the format lacks). The
/// containers on the path are rebuilt from the bottom up (WithChild) rather
/// than written to, and `root` is pointed at the new top.
void ApplyOverride(YAML::Node& root, const ScenarioOverride& o,
                   const std::string& source) {
  const YAML::Node value = LoadOverrideValue(o);
  const std::vector<std::string> parts = SplitPath(o.path);
  // The containers along the path, top first, and the list index of each
  // step (none for a map).
  std::vector<YAML::Node> chain;
  std::vector<std::optional<std::size_t>> indices;
  YAML::Node current = root;
  std::string here;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const std::string& part = parts[k];
    const std::string parent =
        here.empty() ? "the top level" : "'" + here + "'";
    const std::string next = JoinPath(here, part);
    const bool last = k + 1 == parts.size();
    const YAML::Node& lookup = current;
    YAML::Node child;
    if (current.IsSequence()) {
      const std::optional<std::size_t> index = ParseIndex(part);
      const std::size_t size = current.size();
      if (!index) {
        throw ScenarioError(source, next,
                            SetText(o) + ": " + parent + " is a list of " +
                                std::to_string(size) +
                                " element(s); index it with a number, e.g. " +
                                JoinPath(here, "0"));
      }
      if (*index >= size) {
        throw ScenarioError(
            source, next,
            SetText(o) + ": index " + part + " is out of range: " + parent +
                " has " + std::to_string(size) + " element(s)" +
                (size ? " (0 to " + std::to_string(size - 1) + ")" : ""));
      }
      indices.push_back(index);
      if (!last) child.reset(lookup[*index]);
    } else if (current.IsMap()) {
      indices.push_back(std::nullopt);
      if (!last) {
        // A missing key is an invalid node, which reset() refuses.
        const YAML::Node existing = lookup[part];
        child.reset(!existing.IsDefined() || existing.IsNull()
                        ? YAML::Node(YAML::NodeType::Map)
                        : existing);
      }
    } else {
      throw ScenarioError(source, here,
                          SetText(o) + ": " + parent +
                              " holds a single value, not fields or a list, " +
                              "so it has no '" + part + "'");
    }
    chain.push_back(current);
    current.reset(child);
    here = next;
  }
  // reset(), never operator=: assigning to a YAML::Node writes into the
  // node it refers to, which may be shared.
  YAML::Node replacement = value;
  for (std::size_t k = chain.size(); k-- > 0;)
    replacement.reset(WithChild(chain[k], parts[k], indices[k], replacement));
  root.reset(replacement);
}

bool IsPathPrefix(const std::string& prefix, const std::string& path) {
  if (prefix.empty() || path.compare(0, prefix.size(), prefix) != 0)
    return false;
  return path.size() == prefix.size() || path[prefix.size()] == '.';
}

}  // namespace

ScenarioOverride ParseOverride(const std::string& text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos) {
    throw ScenarioError(
        "--set", "",
        "expected PATH=VALUE (e.g. --set solver.k_max=10), got '" +
            Quote(text) + "' without '='");
  }
  std::string path = text.substr(0, equals);
  const auto not_space = [](unsigned char c) { return !std::isspace(c); };
  path.erase(path.begin(), std::find_if(path.begin(), path.end(), not_space));
  path.erase(std::find_if(path.rbegin(), path.rend(), not_space).base(),
             path.end());
  if (path.empty()) {
    throw ScenarioError(
        "--set", "",
        "expected PATH=VALUE with a dotted field path before '=' (e.g. "
        "solver.k_max=10), got '" +
            Quote(text) + "'");
  }
  for (const auto& part : SplitPath(path)) {
    if (part.empty()) {
      throw ScenarioError(
          "--set", path,
          "the path has an empty part; separate names with single dots, e.g. "
          "solver.k_max or evaders.0.gamma");
    }
  }
  return {path, text.substr(equals + 1)};
}

namespace scenario_reading {

void ApplyOverrides(YAML::Node& root,
                    const std::vector<ScenarioOverride>& overrides,
                    const std::string& source) {
  if (!overrides.empty() && root.IsNull())
    root.reset(YAML::Node(YAML::NodeType::Map));
  if (!root.IsMap()) return;
  for (const auto& o : overrides) ApplyOverride(root, o, source);
}

void RethrowNamingOverride(const ScenarioError& error,
                           const std::vector<ScenarioOverride>& overrides) {
  for (auto it = overrides.rbegin(); it != overrides.rend(); ++it) {
    if (IsPathPrefix(it->path, error.field())) {
      throw ScenarioError(error.file(), error.field(),
                          error.message() + " (from " + SetText(*it) + ")");
    }
  }
  throw error;
}

}  // namespace scenario_reading
}  // namespace herdbench
