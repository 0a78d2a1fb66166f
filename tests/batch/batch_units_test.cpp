// Unit tests of the parts of `kinelab batch` that need no process: config variables,
// the trials table, shards, summary reductions, the Slurm script and the trial worker's
// request lines.
#include <stdexcept>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include <kinelab/data.hpp>

#include "kinelab/host/body_model_cache.hpp"
#include "kinelab/host/config_variables.hpp"
#include <kinelab/json.hpp>
#include "kinelab/host/json_writer.hpp"
#include "kinelab/host/pipeline_config.hpp"
#include "kinelab/host/run_summary.hpp"
#include "kinelab/host/slurm_script.hpp"
#include "kinelab/host/trials_table.hpp"
#include "kinelab/host/trial_worker.hpp"
#include "kinelab/host/yaml_value.hpp"

namespace kh = kinelab::host;
using kinelab::Value;

namespace {

std::filesystem::path temp_file(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / ("kinelab_batch_units_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

struct Substituted {
  Value root;
  std::vector<kinelab::host::Diagnostic> problems;
  std::vector<std::pair<std::string, std::string>> used;
};

Substituted substitute(const std::string& yaml, const kh::ConfigVariables& vars) {
  Substituted s;
  s.root = kh::parse_yaml(yaml, "c.yaml");
  kh::DiagnosticSink sink;
  s.used = kh::substitute_variables(s.root, yaml, "c.yaml", vars, sink);
  s.problems = sink.diagnostics();
  return s;
}

kh::ConfigVariables vars(std::vector<std::pair<std::string, std::string>> v) {
  kh::ConfigVariables c;
  c.values = std::move(v);
  c.source = "trials.csv";
  return c;
}

}  // namespace

TEST(ConfigVariables, PlainWholeReferencesAreTypedQuotedOnesStayText) {
  const auto s = substitute("a: ${trial.fps}\nb: '${trial.fps}'\nc: x${trial.fps}\nd: ${trial.cam}\n",
                            vars({{"fps", "100"}, {"cam", "left"}}));
  ASSERT_TRUE(s.problems.empty());
  EXPECT_TRUE(s.root.find("a")->is_integer());
  EXPECT_EQ(s.root.find("a")->as_integer(), 100);
  EXPECT_EQ(s.root.find("b")->as_string(), "100");
  EXPECT_EQ(s.root.find("c")->as_string(), "x100");
  EXPECT_EQ(s.root.find("d")->as_string(), "left");
  EXPECT_EQ(s.root.find("a")->line, 1);  // locations survive
  EXPECT_EQ(s.root.find("d")->line, 4);
}

TEST(ConfigVariables, DefaultsApplyToAbsentColumnsAndEmptyCells) {
  const auto s = substitute("a: ${trial.fps:-59.94}\nb: ${trial.empty:-7}\nc: {k: \"${trial.x:-a,b}\"}\n",
                            vars({{"empty", ""}}));
  ASSERT_TRUE(s.problems.empty());
  EXPECT_DOUBLE_EQ(s.root.find("a")->as_number(), 59.94);
  EXPECT_EQ(s.root.find("b")->as_integer(), 7);
  EXPECT_EQ(s.root.find("c")->find("k")->as_string(), "a,b");
  ASSERT_EQ(s.used.size(), 3u);
  EXPECT_EQ(s.used[0], (std::pair<std::string, std::string>{"fps", "59.94"}));
}

TEST(ConfigVariables, EscapedDollarIsLiteral) {
  const auto s = substitute("a: cost $${trial.x}\n", vars({}));
  ASSERT_TRUE(s.problems.empty());
  EXPECT_EQ(s.root.find("a")->as_string(), "cost ${trial.x}");
}

TEST(ConfigVariables, ProblemsNameLineAndColumnOfTheReference) {
  const auto s = substitute("stages:\n  file: data/${trial.lfet}.csv\n  fps: ${trail.fps}\n  x: ${trial.\n",
                            vars({{"left", "a"}}));
  ASSERT_EQ(s.problems.size(), 3u);
  EXPECT_EQ(s.problems[0].where.line, 2);
  EXPECT_EQ(s.problems[0].where.column, 14);  // the '$' of ${trial.lfet}
  EXPECT_NE(s.problems[0].message.find("trials.csv has no column 'lfet' (did you mean 'left'?)"), std::string::npos)
      << s.problems[0].message;
  EXPECT_EQ(s.problems[1].where.line, 3);
  EXPECT_EQ(s.problems[1].where.column, 8);
  EXPECT_NE(s.problems[1].message.find("unknown variable 'trail.fps'"), std::string::npos);
  EXPECT_NE(s.problems[2].message.find("unterminated"), std::string::npos);
}

TEST(ConfigVariables, LoadPipelineConfigThrowsTheReferencesAlone) {
  const auto file = temp_file("v.yaml", "kinelab: 1\nname: v\nstages:\n  - id: a\n    use: input.points3d\n    with:\n"
                                        "      file: ${trial.f}\n");
  try {
    kh::load_pipeline_config(file, {}, {});
    FAIL() << "expected a ConfigError";
  } catch (const kh::ConfigError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].where.line, 7);
    EXPECT_EQ(e.diagnostics()[0].where.column, 13);
    EXPECT_NE(e.diagnostics()[0].message.find("no --var f=VALUE was given"), std::string::npos);
  }
  kh::ConfigVariables v;
  v.values = {{"f", "p.csv"}};
  const auto cfg = kh::load_pipeline_config(file, {}, v);
  EXPECT_EQ(cfg.stages.at(0).with.find("file")->as_string(), "p.csv");
}

// The batch reads and parses the config once (a template) and substitutes each trial's
// values into a copy: each trial must get what a fresh load of the file gives it, and one
// trial's values must not leak into the template (the next trial sees the references).
TEST(ConfigVariables, OneTemplateServesEveryTrialLikeAFreshLoad) {
  const auto file = temp_file("t.yaml", "kinelab: 1\nname: t\nstages:\n  - id: a\n    use: input.points3d\n    with:\n"
                                        "      file: ${trial.f}\n      fps: ${trial.fps:-100}\n");
  const kh::ConfigTemplate tmpl = kh::read_config_template(file);
  for (const auto& [f, fps] : std::vector<std::pair<std::string, std::string>>{{"a.csv", "120"}, {"b.csv", ""}, {"c.csv", "59.94"}}) {
    kh::ConfigVariables v;
    v.values = {{"f", f}, {"fps", fps}};
    const auto from_template = kh::load_pipeline_config(tmpl, {}, v);
    const auto fresh = kh::load_pipeline_config(file, {}, v);
    EXPECT_EQ(from_template.stages.at(0).with.find("file")->as_string(), f);
    EXPECT_EQ(from_template.stages.at(0).with.find("file")->as_string(), fresh.stages.at(0).with.find("file")->as_string());
    EXPECT_EQ(from_template.stages.at(0).with.find("fps")->to_text(), fresh.stages.at(0).with.find("fps")->to_text());
    EXPECT_EQ(from_template.variables, fresh.variables);
    EXPECT_EQ(from_template.text, fresh.text);
    EXPECT_EQ(from_template.file, fresh.file);
  }
  try {
    kh::load_pipeline_config(tmpl, {}, {});
    FAIL() << "expected a ConfigError: the template must still hold the reference";
  } catch (const kh::ConfigError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].where.line, 7);
  }
}

// The batch reads run.json and summary.json back with parse_json: what JsonWriter writes
// (the host's own writer, an independent piece of code) must read back to the same values,
// doubles bit for bit; hand-written JSON covers escapes and surrogate pairs; malformed
// text is an error naming the byte.
TEST(JsonValue, ReadsBackWhatTheHostWritesAndRefusesMalformedText) {
  kh::JsonWriter j;
  j.begin_object();
  j.key("status");
  j.value("ok \"quoted\" \\ tab\t line\n \x01 ü");
  j.key("duration_s");
  j.value(0.1 + 0.2);
  j.key("tiny");
  j.value(5e-324);
  j.key("count");
  j.value(std::int64_t{-9007199254740993});
  j.key("stages");
  j.begin_array();
  j.begin_object();
  j.key("duration_s");
  j.value(1e300);
  j.end_object();
  j.end_array();
  j.end_object();
  const Value v = kinelab::parse_json(j.str(), "run.json");
  EXPECT_EQ(v.find("status")->as_string(), "ok \"quoted\" \\ tab\t line\n \x01 ü");
  EXPECT_EQ(v.find("duration_s")->as_number(), 0.1 + 0.2);
  EXPECT_EQ(v.find("tiny")->as_number(), 5e-324);
  EXPECT_EQ(v.find("count")->as_integer(), -9007199254740993);
  EXPECT_EQ(v.find("stages")->as_list().at(0).find("duration_s")->as_number(), 1e300);
  EXPECT_EQ(kinelab::parse_json(R"(["\u00e9\ud83d\ude00", true, false, null, {}, []])", "x").to_text(),
            kinelab::parse_json("[\"\xc3\xa9\xf0\x9f\x98\x80\", true, false, null, {}, []]", "x").to_text());
  EXPECT_EQ(kinelab::parse_json(R"("\ud83d\ude00")", "x").as_string(), "\xf0\x9f\x98\x80");
  for (const std::string& bad : std::vector<std::string>{"", "{", "[1,]", "{\"a\" 1}", "01", "1.", "-", "\"\\ud800\"", "\"a", "tru", "[1] x",
                                "\"\x01\"", "1e999", std::string(300, '[') + std::string(300, ']')}) {
    try {
      kinelab::parse_json(bad, "f.json");
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const kinelab::Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("f.json:1: not valid JSON at byte ", 0), 0u) << e.what();
    }
  }
}

// Every trial's validation names the same model file: it is parsed once and shared while
// the file is unchanged, and read again (a new model) once it changes.
TEST(BodyModelCache, SharesAnUnchangedModelAndRereadsAChangedOne) {
  std::ifstream in(std::string(KINELAB_SOURCE_DIR) + "/configs/models/hurdler.yaml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(text.empty());
  const auto file = temp_file("model.yaml", text);
  const auto a = kh::load_body_model_cached(file);
  const auto b = kh::load_body_model_cached(file);
  EXPECT_EQ(a.get(), b.get());
  EXPECT_EQ(a->landmarks.size(), 15u);
  const std::size_t at = text.find("\nname:");  // the top-level name, not one in a comment
  ASSERT_NE(at, std::string::npos);
  std::string renamed = text;
  renamed.insert(text.find('\n', at + 1), "_two");  // another size: a changed file
  std::ofstream(file, std::ios::trunc) << renamed;
  const auto c = kh::load_body_model_cached(file);
  EXPECT_NE(c.get(), a.get());
  EXPECT_EQ(c->name, a->name + "_two");
}

TEST(TrialsTable, ReadsQuotedFieldsAndRefusesBadRowsAtTheirLine) {
  const auto ok = temp_file("ok.csv", "# a comment\ntrial,file,fps\nt1,\"a,b.csv\",100\n\nt2,\"say \"\"x\"\"\",\r\n");
  const auto trials = kh::read_trials(ok);
  ASSERT_EQ(trials.size(), 2u);
  EXPECT_EQ(trials[0].name, "t1");
  EXPECT_EQ(trials[0].line, 3);
  EXPECT_EQ(*trials[0].variables.find("file"), "a,b.csv");
  EXPECT_EQ(*trials[1].variables.find("file"), "say \"x\"");
  EXPECT_EQ(*trials[1].variables.find("fps"), "");
  const auto bad = temp_file("bad.csv", "trial,fps\nt1,1\nt1,2\n../x,3\nt4\n");
  try {
    kh::read_trials(bad);
    FAIL();
  } catch (const kh::ConfigError& e) {
    ASSERT_EQ(e.diagnostics().size(), 3u);
    EXPECT_EQ(e.diagnostics()[0].where.line, 3);
    EXPECT_NE(e.diagnostics()[0].message.find("appears twice"), std::string::npos);
    EXPECT_EQ(e.diagnostics()[1].where.line, 4);
    EXPECT_EQ(e.diagnostics()[2].where.line, 5);
    EXPECT_NE(e.diagnostics()[2].message.find("1 fields, the header 2"), std::string::npos);
  }
  EXPECT_THROW(kh::read_trials(temp_file("nohead.csv", "name,fps\na,1\n")), kh::ConfigError);
}

TEST(Shards, AreDisjointCompleteAndDeterministic) {
  std::string text = "trial\n";
  for (int i = 0; i < 23; ++i) text += "t" + std::to_string(i) + "\n";
  const auto trials = kh::read_trials(temp_file("s.csv", text));
  std::vector<int> seen(trials.size(), 0);
  for (int k = 1; k <= 4; ++k) {
    const auto part = kh::shard_of(trials, k, 4);
    EXPECT_GE(part.size(), 5u);
    for (const auto& t : part) ++seen[t.index];
    EXPECT_EQ(kh::shard_of(trials, k, 4).front().name, part.front().name);
  }
  for (int n : seen) EXPECT_EQ(n, 1);
}

TEST(RunSummary, ReductionsMatchClosedForm) {
  // Series y = 2 t + 1 sampled at 10 Hz from t0 = -0.5 s (11 samples); one sample missing.
  auto series = std::make_shared<kinelab::SeriesSet>();
  series->fps = 10;
  series->t0_s = -0.5;
  series->series = {{"y", "deg", ""}};
  series->values.resize(11, 1);
  for (int f = 0; f < 11; ++f) series->values(f, 0) = 2.0 * series->time_s(f) + 1.0;
  series->values(10, 0) = std::nan("");
  auto events = std::make_shared<kinelab::EventList>();
  events->events = {{"takeoff", 0.05, ""}, {"touchdown", 0.2, ""}, {"takeoff", 0.33, ""}};
  kinelab::Outputs s_out, e_out;
  s_out.add("series", std::shared_ptr<const kinelab::SeriesSet>(series));
  e_out.add("events", std::shared_ptr<const kinelab::EventList>(events));
  const Value spec = kh::parse_yaml(
      "mn: {from: m.y, reduce: min}\nmx: {from: m.y, reduce: max}\nmean: {from: m.y, reduce: mean}\n"
      "last: {from: m.y, reduce: last}\nat: {from: m.y, at: e.takeoff, occurrence: 2}\n"
      "t: {from: e.takeoff, reduce: time}\nn: {from: e.takeoff, reduce: count}\nmissing: {from: m.z, reduce: min}\n",
      "s.yaml");
  kh::DiagnosticSink sink;
  auto items = kh::read_summary(spec, "s.yaml", {"m", "e"}, sink);
  ASSERT_TRUE(sink.empty());
  kh::RunSummary summary(items);
  summary.on_stage("m", s_out);
  summary.on_stage("e", e_out);
  const auto v = summary.compute();
  ASSERT_EQ(v.size(), 8u);
  // y at the present samples t = -0.5 .. 0.4: min 0, max 1.8, mean 0.9, last 1.8.
  EXPECT_NEAR(v[0].value, 0.0, 1e-12);
  EXPECT_NEAR(v[1].value, 1.8, 1e-12);
  EXPECT_NEAR(v[2].value, 0.9, 1e-12);
  EXPECT_NEAR(v[3].value, 1.8, 1e-12);
  // Linear interpolation of a linear series is exact: y(0.33) = 1.66 (1e-12: rounding only).
  EXPECT_NEAR(v[4].value, 1.66, 1e-12);
  EXPECT_EQ(v[4].unit, "deg");
  EXPECT_DOUBLE_EQ(v[5].value, 0.05);
  EXPECT_DOUBLE_EQ(v[6].value, 2.0);
  EXPECT_TRUE(std::isnan(v[7].value));
  EXPECT_NE(v[7].error.find("'z'"), std::string::npos);
}

TEST(RunSummary, SpecProblemsAreConfigErrorsAtTheirLine) {
  const Value spec = kh::parse_yaml("a: {from: knee.y, reduce: mena}\nb: {from: kne.y, reduce: max}\n"
                                    "c: {from: knee.y, reduce: max, unit: deg}\nd: {from: knee.y}\n", "s.yaml");
  kh::DiagnosticSink sink;
  kh::read_summary(spec, "s.yaml", {"knee"}, sink);
  const auto& d = sink.diagnostics();
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(d[0].where.line, 1);
  EXPECT_NE(d[0].message.find("did you mean 'mean'"), std::string::npos) << d[0].message;
  EXPECT_NE(d[1].message.find("unknown stage 'kne'"), std::string::npos);
  EXPECT_NE(d[2].message.find("unknown key 'unit'"), std::string::npos);
  EXPECT_NE(d[3].message.find("needs 'reduce:'"), std::string::npos);
}

TEST(SlurmScript, IsAnArrayWhoseTaskIdPicksTheShard) {
  kh::SlurmOptions o;
  o.job_name = "kinelab-x";
  o.shards = 4;
  o.cpus_per_task = 2;
  o.log_pattern = "/o/.batch/slurm-%A_%a.out";
  o.command = {"/bin/kinelab", "batch", "/c/it's.yaml", "--trials", "/t.csv", "--out", "/o"};
  const std::string s = kh::slurm_script(o);
  EXPECT_NE(s.find("#SBATCH --array=1-4\n"), std::string::npos);
  EXPECT_NE(s.find("#SBATCH --cpus-per-task=2\n"), std::string::npos);
  EXPECT_NE(s.find("'/c/it'\\''s.yaml'"), std::string::npos);
  EXPECT_NE(s.find("--shard \"${SLURM_ARRAY_TASK_ID}/4\""), std::string::npos);
}

// A line break in an #SBATCH value would start a shell line of the job script: refused.
TEST(SlurmScript, RefusesALineBreakInAnSbatchValue) {
  kh::SlurmOptions o;
  o.job_name = "kinelab-x";
  o.shards = 2;
  o.log_pattern = "/o/slurm-%A_%a.out";
  o.command = {"/bin/kinelab", "batch"};
  o.partition = "short\nrm -rf ~";
  try {
    (void)kh::slurm_script(o);
    FAIL() << "a partition with a line break was written into the script";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("#SBATCH --partition holds a control character (byte 10)"), std::string::npos)
        << e.what();
  }
  o.partition = "short";
  o.mem = "4G\r";
  EXPECT_THROW((void)kh::slurm_script(o), std::invalid_argument);
}

TEST(TrialRequest, RoundTripsAnyArgumentOnOneLine) {
  // A CSV cell may hold tabs, line feeds and backslashes; the request stays one line.
  const kh::TrialRequest r{"/out/.batch/logs/t 1.log",
                           {"run", "c.yaml", "--var", "note=a\tb\nc\\d", "--var", "empty=", "--set", "x.y=\\t"}};
  const std::string line = kh::encode_trial_request(r);
  ASSERT_EQ(line.back(), '\n');
  EXPECT_EQ(line.find('\n'), line.size() - 1);
  const auto back = kh::decode_trial_request(line.substr(0, line.size() - 1));
  EXPECT_EQ(back.log_file, r.log_file);
  EXPECT_EQ(back.args, r.args);
}

TEST(TrialRequest, RefusesWhatNoBatchWrites) {
  EXPECT_THROW(kh::decode_trial_request(""), std::invalid_argument);             // no log file
  EXPECT_THROW(kh::decode_trial_request("/log"), std::invalid_argument);         // no arguments
  EXPECT_THROW(kh::decode_trial_request("/log\trun\\"), std::invalid_argument);  // lone backslash
  EXPECT_THROW(kh::decode_trial_request("/log\tr\\x"), std::invalid_argument);   // unknown escape
}
