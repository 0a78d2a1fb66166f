#include "kinelab/host/batch_report.hpp"

#include <cmath>
#include <map>

#include <kinelab/number_text.hpp>

#include "kinelab/host/json_writer.hpp"
#include "kinelab/host/run_record.hpp"
#include "kinelab/host/sha256.hpp"
#include <kinelab/json.hpp>

namespace kinelab::host {
namespace {

std::string text_of(const Value* v) { return v && v->is_string() ? v->as_string() : std::string(); }
double number_of(const Value* v) { return v && v->is_number() ? v->as_number() : 0.0; }

// RFC 4180: quote a field holding a comma, a quote or a line break.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

std::string batch_json(const BatchRecord& r) {
  JsonWriter j;
  j.begin_object();
  j.key("kinelab_version");
  j.value(host_version());
  j.key("started_utc");
  j.value(r.started_utc);
  j.key("status");
  j.value(r.status);
  j.key("config");
  j.begin_object();
  j.key("file");
  j.value(r.config_file);
  j.key("sha256");
  j.value(r.config_sha256);
  j.end_object();
  j.key("trials_file");
  j.value(r.trials_file);
  if (!r.shard.empty()) {
    j.key("shard");
    j.value(r.shard);
  }
  j.key("jobs");
  j.value(r.jobs);
  j.key("workers_started");
  j.value(static_cast<std::int64_t>(r.workers_started));
  j.key("duration_s");
  j.value(r.duration_s);
  std::map<std::string, int> counts{{"ok", 0}, {"reused", 0}, {"failed", 0}, {"interrupted", 0}, {"not_run", 0}};
  for (const auto& t : r.trials) {
    ++counts[t.status];
    if (t.reused) ++counts["reused"];
  }
  j.key("counts");
  j.begin_object();
  for (const auto& [k, n] : counts) {
    j.key(k);
    j.value(n);
  }
  j.end_object();
  j.key("trials");
  j.begin_array();
  for (const auto& t : r.trials) {
    j.begin_object();
    j.key("trial");
    j.value(t.trial);
    j.key("status");
    j.value(t.status);
    j.key("reused");
    j.value(t.reused);
    j.key("wall_s");
    j.value(t.wall_s);
    j.key("run_s");
    j.value(t.run_s);
    j.key("stages_s");
    j.value(t.stages_s);
    if (!t.exit.empty()) {
      j.key("exit");
      j.value(t.exit);
    }
    if (!t.error.empty()) {
      j.key("error");
      j.value(t.error);
    }
    if (!t.fingerprint.empty()) {
      j.key("fingerprint");
      j.value(t.fingerprint);
    }
    if (t.worker) {
      j.key("worker");
      j.value(static_cast<std::int64_t>(t.worker));
    }
    j.end_object();
  }
  j.end_array();
  j.end_object();
  return j.str();
}

BatchRecord read_batch_json(const std::filesystem::path& file) {
  const Value root = load_json_file(file);
  BatchRecord r;
  r.status = text_of(root.find("status"));
  r.started_utc = text_of(root.find("started_utc"));
  r.shard = text_of(root.find("shard"));
  r.trials_file = text_of(root.find("trials_file"));
  r.duration_s = number_of(root.find("duration_s"));
  r.workers_started = static_cast<std::size_t>(number_of(root.find("workers_started")));
  if (const Value* c = root.find("config")) {
    r.config_file = text_of(c->find("file"));
    r.config_sha256 = text_of(c->find("sha256"));
  }
  if (const Value* trials = root.find("trials"); trials && trials->is_list())
    for (const auto& t : trials->as_list()) {
      TrialOutcome o;
      o.trial = text_of(t.find("trial"));
      o.status = text_of(t.find("status"));
      o.reused = t.find("reused") && t.find("reused")->is_bool() && t.find("reused")->as_bool();
      o.wall_s = number_of(t.find("wall_s"));
      o.run_s = number_of(t.find("run_s"));
      o.stages_s = number_of(t.find("stages_s"));
      o.exit = text_of(t.find("exit"));
      o.error = text_of(t.find("error"));
      o.fingerprint = text_of(t.find("fingerprint"));
      o.worker = static_cast<long>(number_of(t.find("worker")));
      r.trials.push_back(o);
    }
  return r;
}

std::optional<RunJsonFacts> read_run_json(const std::filesystem::path& run_json, bool check_artifacts) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(run_json, ec)) return std::nullopt;
  Value root;
  try {
    root = load_json_file(run_json);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (!root.is_map()) return std::nullopt;
  RunJsonFacts f;
  f.status = text_of(root.find("status"));
  f.error = text_of(root.find("error"));
  f.fingerprint = text_of(root.find("fingerprint"));
  f.duration_s = number_of(root.find("duration_s"));
  if (const Value* stages = root.find("stages"); stages && stages->is_list())
    for (const auto& s : stages->as_list()) f.stages_s += number_of(s.find("duration_s"));
  if (check_artifacts) {
    f.artifacts_intact = true;
    const Value* arts = root.find("artifacts");
    if (!arts || !arts->is_list()) f.artifacts_intact = false;
    else
      for (const auto& a : arts->as_list()) {
        const auto file = run_json.parent_path() / text_of(a.find("path"));
        const auto bytes = std::filesystem::file_size(file, ec);
        if (ec || static_cast<double>(bytes) != number_of(a.find("bytes")) ||
            sha256_file(file) != text_of(a.find("sha256"))) {
          f.artifacts_intact = false;
          break;
        }
      }
  }
  return f;
}

std::string summary_csv(const std::vector<TrialOutcome>& outcomes, const std::vector<std::string>& names,
                        const std::filesystem::path& out_dir) {
  std::string out = "trial,status";
  for (const auto& n : names) out += "," + csv_field(n);
  out += "\n";
  for (const auto& t : outcomes) {
    std::map<std::string, std::string> values;
    if (t.status == "ok") {
      try {
        const auto file = out_dir / t.trial / "summary.json";
        if (std::filesystem::is_regular_file(file)) {
          const Value root = load_json_file(file);
          if (const Value* list = root.find("values"); list && list->is_list())
            for (const auto& v : list->as_list())
              if (const Value* x = v.find("value"); x && x->is_number())
                values[text_of(v.find("name"))] = number_text(x->as_number());
        }
      } catch (const std::exception&) {
        // an unreadable summary.json leaves the row's values empty
      }
    }
    out += csv_field(t.trial) + "," + t.status;
    for (const auto& n : names) out += "," + (values.count(n) ? values.at(n) : std::string());
    out += "\n";
  }
  return out;
}

}  // namespace kinelab::host
