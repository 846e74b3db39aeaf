#include "config/smart_config.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "config/config_keys.h"
#include "core/error.h"
#include "core/file_read.h"

namespace smart {
namespace {

using nlohmann::json;

std::string rangeText(double lo, double hi) {
  std::ostringstream s;
  s << lo << " to ";
  if (std::isinf(hi))
    s << "inf";
  else
    s << hi;
  return s.str();
}

// Dotted key paths of the section being walked.
class KeyPath {
 public:
  void push(const char* key) { keys_.emplace_back(key); }
  void pop() { keys_.pop_back(); }
  std::string of(const char* key) const {
    std::string s;
    for (const auto& k : keys_) s += k + ".";
    return s + key;
  }

 private:
  std::vector<std::string> keys_;
};

// Reads each key present, checks its type and range, and refuses keys no struct has.
class JsonReader final : public ParamVisitor {
 public:
  JsonReader(const json& root, std::string source) : source_(std::move(source)) {
    if (!root.is_object()) fail("", "the top level must be an object of sections");
    stack_.push_back(&root);
  }
  void number(const char* key, double& v, const char* what, double lo, double hi) override {
    const json* j = find(key);
    if (!j) return;
    double x;
    if (j->is_number()) {
      x = j->get<double>();
    } else if (j->is_string() && std::isinf(hi) &&
               (j->get<std::string>() == "inf" || j->get<std::string>() == "infinity")) {
      x = INFINITY;
    } else {
      fail(key, "expected a number from " + rangeText(lo, hi) + ", got " + j->dump());
    }
    if (!(x >= lo && x <= hi))
      fail(key, "expected a number from " + rangeText(lo, hi) + ", got " + j->dump());
    v = x;
  }
  void integer(const char* key, int& v, const char* what, int lo, int hi) override {
    const json* j = find(key);
    if (!j) return;
    if (!j->is_number_integer() || j->get<int64_t>() < lo || j->get<int64_t>() > hi)
      fail(key, "expected an integer from " + std::to_string(lo) + " to " + std::to_string(hi) +
                    ", got " + j->dump());
    v = j->get<int>();
  }
  void count(const char* key, uint64_t& v, const char* what) override {
    const json* j = find(key);
    if (!j) return;
    if (!j->is_number_unsigned()) fail(key, "expected a whole number >= 0, got " + j->dump());
    v = j->get<uint64_t>();
  }
  void flag(const char* key, bool& v, const char* what) override {
    const json* j = find(key);
    if (!j) return;
    if (!j->is_boolean()) fail(key, "expected true or false, got " + j->dump());
    v = j->get<bool>();
  }
  void text(const char* key, std::string& v, const char* what,
            std::initializer_list<const char*> choices) override {
    const json* j = find(key);
    if (!j) return;
    std::string allowed;
    bool ok = choices.size() == 0;
    for (const char* c : choices) {
      allowed += std::string(allowed.empty() ? "" : ", ") + c;
      ok |= j->is_string() && j->get<std::string>() == c;
    }
    if (!j->is_string() || !ok)
      fail(key, choices.size() ? "expected one of " + allowed + ", got " + j->dump()
                               : "expected a string, got " + j->dump());
    v = j->get<std::string>();
  }
  void numbers(const char* key, std::vector<double>& v, const char* what, double lo,
               double hi) override {
    const json* j = find(key);
    if (!j) return;
    std::vector<double> out;
    const std::string expected = "expected a list of numbers from " + rangeText(lo, hi);
    if (!j->is_array()) fail(key, expected + ", got " + j->dump());
    for (const json& x : *j) {
      if (!x.is_number() || !(x.get<double>() >= lo && x.get<double>() <= hi))
        fail(key, expected + ", got " + x.dump() + " in it");
      out.push_back(x.get<double>());
    }
    v = std::move(out);
  }
  void enter(const char* key, const char* what) override {
    const json* j = find(key);
    if (j && !j->is_object()) fail(key, "expected a section (an object), got " + j->dump());
    stack_.push_back(j);
    path_.push(key);
  }
  void leave() override {
    finishSection();
    stack_.pop_back();
    path_.pop();
  }
  // Refuses the keys of the section being left (or the top level) that no struct has.
  void finishSection() {
    const json* here = stack_.back();
    if (!here) return;
    for (const auto& [key, value] : here->items())
      if (!seen_.count(path_.of(key.c_str()))) fail(key.c_str(), "unknown key");
  }

 private:
  const json* find(const char* key) {
    const json* here = stack_.back();
    seen_.insert(path_.of(key));
    if (!here || !here->contains(key)) return nullptr;
    return &(*here)[key];
  }
  [[noreturn]] void fail(const char* key, const std::string& message) const {
    throw SmartError(source_ + ": " + (*key ? "key " + path_.of(key) + ": " : "") + message);
  }
  std::string source_;
  std::vector<const json*> stack_;
  KeyPath path_;
  std::set<std::string> seen_;
};

json numberJson(double v) { return std::isinf(v) ? json("inf") : json(v); }

class JsonWriter final : public ParamVisitor {
 public:
  void number(const char* key, double& v, const char*, double, double) override {
    top()[key] = numberJson(v);
  }
  void integer(const char* key, int& v, const char*, int, int) override { top()[key] = v; }
  void count(const char* key, uint64_t& v, const char*) override { top()[key] = v; }
  void flag(const char* key, bool& v, const char*) override { top()[key] = v; }
  void text(const char* key, std::string& v, const char*,
            std::initializer_list<const char*>) override {
    top()[key] = v;
  }
  void numbers(const char* key, std::vector<double>& v, const char*, double, double) override {
    top()[key] = v;
  }
  void enter(const char* key, const char*) override {
    top()[key] = json::object();
    stack_.push_back(&top()[key]);
  }
  void leave() override { stack_.pop_back(); }
  json root = json::object();

 private:
  json& top() { return stack_.empty() ? root : *stack_.back(); }
  std::vector<json*> stack_;
};

// JSON with a comment above each key: what it is and its range.
class Describer final : public ParamVisitor {
 public:
  void number(const char* key, double& v, const char* what, double lo, double hi) override {
    item(key, numberJson(v).dump(), std::string(what) + " [" + rangeText(lo, hi) + "]");
  }
  void integer(const char* key, int& v, const char* what, int lo, int hi) override {
    item(key, std::to_string(v),
         std::string(what) + " [" + std::to_string(lo) + " to " + std::to_string(hi) + "]");
  }
  void count(const char* key, uint64_t& v, const char* what) override {
    item(key, std::to_string(v), std::string(what) + " [0 or more]");
  }
  void flag(const char* key, bool& v, const char* what) override {
    item(key, v ? "true" : "false", std::string(what) + " [true, false]");
  }
  void text(const char* key, std::string& v, const char* what,
            std::initializer_list<const char*> choices) override {
    std::string c;
    for (const char* x : choices) c += std::string(c.empty() ? " [" : ", ") + x;
    item(key, json(v).dump(), what + c + (c.empty() ? "" : "]"));
  }
  void numbers(const char* key, std::vector<double>& v, const char* what, double lo,
               double hi) override {
    item(key, json(v).dump(), std::string(what) + " [each " + rangeText(lo, hi) + "]");
  }
  void enter(const char* key, const char* what) override {
    separate();
    out_ << indent() << "// " << what << "\n" << indent() << json(key).dump() << ": {";
    first_.push_back(true);
  }
  void leave() override {
    first_.pop_back();
    out_ << "\n" << indent() << "}";
  }
  std::string text() { return "{" + out_.str() + "\n}\n"; }

 private:
  void separate() {
    if (!first_.back()) out_ << ",";
    first_.back() = false;
    out_ << "\n";
  }
  void item(const char* key, const std::string& value, const std::string& comment) {
    separate();
    out_ << indent() << "// " << comment << "\n" << indent() << json(key).dump() << ": " << value;
  }
  std::string indent() const { return std::string(2 * first_.size(), ' '); }
  std::ostringstream out_;
  std::vector<bool> first_ = {true};
};

}  // namespace

SmartConfig configFromJson(const json& j, const std::string& source) {
  return configFromJson(j, source, SmartConfig{});
}

SmartConfig configFromJson(const json& j, const std::string& source, const SmartConfig& start) {
  SmartConfig c = start;
  JsonReader reader(j, source);
  visitParams(reader, c);
  reader.finishSection();
  // What one key's range cannot say: the parameters' own cross-checks.
  try {
    c.memory.art.validate();
    c.memory.gain.validate();
    validate(c.vergence);
    validate(c.camera.model, "camera.model");
  } catch (const SmartError& e) {
    throw SmartError(source + ": " + e.what());
  }
  return c;
}

json readJsonFile(const std::filesystem::path& path, const char* what) {
  const std::string text = readFileBytes(path, std::string(what) + " file", std::size_t{16} << 20);
  try {
    return json::parse(text, nullptr, true, /*ignore_comments=*/true);
  } catch (const json::parse_error& e) {
    throw SmartError(path.string() + ": not a JSON " + what + " (byte " + std::to_string(e.byte) +
                     ": " + e.what() + ")");
  } catch (const json::exception& e) {  // a number too large for a double: 1e871
    throw SmartError(path.string() + ": not a JSON " + what + " (" + e.what() + ")");
  }
}

SmartConfig loadConfig(const std::filesystem::path& path) {
  return configFromJson(readJsonFile(path, "configuration"), path.string());
}

CameraModelParams loadCameraModel(const std::string& spec) {
  for (const char* name : {"ideal", "typical", "harsh"})
    if (spec == name) return cameraPreset(spec);
  if (!std::filesystem::is_regular_file(spec))
    throw SmartError("--camera: '" + spec +
                     "' is neither a preset (ideal, typical, harsh) nor a camera model file");
  const json model = readJsonFile(spec, "camera model");
  if (!model.is_object())
    throw SmartError(spec + ": a camera model file is a JSON object of camera.model's keys");
  // "preset" gives the starting values, the file's other keys override them; read where the
  // configuration has them, so that a file and camera.model have one list of keys.
  SmartConfig start;
  if (model.contains("preset")) {
    if (!model["preset"].is_string())
      throw SmartError(spec + ": camera.model.preset must be a string (ideal, typical, harsh)");
    try {
      start.camera.model = cameraPreset(model["preset"].get<std::string>());
    } catch (const SmartError& e) {
      throw SmartError(spec + ": " + e.what());
    }
  }
  return configFromJson(json{{"camera", {{"model", model}}}}, spec, start).camera.model;
}

json configJson(const SmartConfig& config) {
  SmartConfig copy = config;
  JsonWriter w;
  visitParams(w, copy);
  return w.root;
}

std::string describeConfig(const SmartConfig& config) {
  SmartConfig copy = config;
  Describer d;
  visitParams(d, copy);
  return d.text();
}

}  // namespace smart
