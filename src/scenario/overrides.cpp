#include "allmin/scenario/overrides.hpp"

#include "allmin/model_file/yaml_reader.hpp"

#include <algorithm>
#include <stdexcept>

namespace allmin {
namespace {

std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> parts;
  size_t begin = 0;
  while (true) {
    const size_t dot = key.find('.', begin);
    parts.push_back(key.substr(begin, dot == std::string::npos ? std::string::npos : dot - begin));
    if (dot == std::string::npos) return parts;
    begin = dot + 1;
  }
}

bool is_index(const std::string& part) {
  return !part.empty() &&
         std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// A deep copy of `node` made of fresh nodes, which carry no source position: errors found in
// an override's value then have no line, as none in the file can be meant.
YAML::Node without_marks(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return YAML::Node(node.Scalar());
    case YAML::NodeType::Sequence: {
      YAML::Node out(YAML::NodeType::Sequence);
      for (const YAML::Node& item : node) out.push_back(without_marks(item));
      return out;
    }
    case YAML::NodeType::Map: {
      YAML::Node out(YAML::NodeType::Map);
      for (auto it = node.begin(); it != node.end(); ++it)
        out[it->first.Scalar()] = without_marks(it->second);
      return out;
    }
    default:
      return YAML::Node(YAML::NodeType::Null);
  }
}

void apply_one(const std::string& file, YAML::Node& root, const ScenarioOverride& o) {
  const auto fail = [&](const std::string& message) {
    throw ModelError(file, {}, "override '" + o.key + "'", message);
  };
  const std::vector<std::string> parts = split_key(o.key);
  const YAML::Node value = without_marks(o.value);
  YAML::Node node;
  node.reset(root);  // reset, not =: assignment would overwrite the node in the tree
  std::string path;  // the parts so far, for messages
  for (size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const bool last = i + 1 == parts.size();
    if (part.empty()) fail("empty key part (keys are names joined by '.')");
    const std::string where = path.empty() ? "the scenario" : "'" + path + "'";
    path += (path.empty() ? "" : ".") + part;
    YAML::Node next;
    if (node.IsSequence()) {
      if (!is_index(part)) fail(where + " is a list: " + echo(part) + " is not an index");
      const size_t index = std::stoul(part);
      if (index >= node.size()) {
        fail("index " + part + " is out of range: " + where + " has " +
             std::to_string(node.size()) + (node.size() == 1 ? " entry" : " entries"));
      }
      if (last) {
        node[index] = value;
        return;
      }
      next.reset(node[index]);
    } else if (node.IsMap() || node.IsNull()) {
      // A null value (`initial:` with nothing after it) becomes a mapping, as a missing one.
      if (last) {
        node[part] = value;
        return;
      }
      if (!node[part].IsDefined()) node[part] = YAML::Node(YAML::NodeType::Map);
      next.reset(node[part]);
    } else {
      fail(where + " is a value (" + echo(node.Scalar()) + "), not a mapping or a list");
    }
    node.reset(next);
  }
}

// Whether `field` is `prefix` or lies below it (prefix.x, prefix[i]).
bool at_or_below(const std::string& field, const std::string& prefix) {
  if (field.compare(0, prefix.size(), prefix) != 0) return false;
  return field.size() == prefix.size() || field[prefix.size()] == '.' ||
         field[prefix.size()] == '[';
}

}  // namespace

ScenarioOverride parse_override(const std::string& assignment) {
  const size_t equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0) {
    throw std::invalid_argument("--set " + echo(assignment) + ": expected KEY=VALUE");
  }
  ScenarioOverride o{assignment.substr(0, equals), {}};
  const std::string value = assignment.substr(equals + 1);
  // An empty value is YAML's null (the field's reader then says what it expected); any other
  // goes through the files' own checks: one document, no tags.
  if (value.find_first_not_of(" \t") == std::string::npos) return o;
  try {
    o.value = yaml::load_text("--set value", value);
  } catch (const ModelError& e) {
    throw std::invalid_argument("--set " + echo(assignment) + ": " + e.message());
  }
  return o;
}

std::string override_field(const std::string& key) {
  std::string field;
  for (const std::string& part : split_key(key)) {
    if (is_index(part) && !field.empty()) {
      field += "[" + part + "]";
    } else {
      field += (field.empty() ? "" : ".") + part;
    }
  }
  return field;
}

void apply_overrides(const std::string& file, YAML::Node& root,
                     const std::vector<ScenarioOverride>& overrides) {
  for (const ScenarioOverride& o : overrides) apply_one(file, root, o);
}

ModelError attribute_override_error(const ModelError& error, const std::string& file,
                                    const std::vector<ScenarioOverride>& overrides) {
  if (error.file() != file || error.line() != 0) return error;
  const ScenarioOverride* best = nullptr;
  size_t best_length = 0;
  for (const ScenarioOverride& o : overrides) {
    const std::string field = override_field(o.key);
    if (at_or_below(error.field(), field) && (best == nullptr || field.size() >= best_length)) {
      best = &o;
      best_length = field.size();
    }
  }
  if (best == nullptr) return error;
  const bool same = error.field() == override_field(best->key);
  return ModelError(file, {}, "override '" + best->key + "'",
                    same ? error.message() : error.field() + ": " + error.message());
}

}  // namespace allmin
