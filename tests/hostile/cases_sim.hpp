// Hostile cases of issue 24: merge and sim (included by hostile.cpp, inside its namespace, after its helpers).
#pragma once

// A real shard of `sim --bouts 2 --rounds 1 --shard K/2` (the fuzz seeds), as JSON to mutate.
json shard_seed(int k) { return json::parse(slurp(src("tests/fuzz/seeds/merge/shard" + std::to_string(k) + ".json"))); }
std::string shard_text(const json& j) { return j.dump(2) + "\n"; }
std::string mini_bout_glb() { return src("tests/data/bout/mini_bout.glb"); }

// `sim merge s1.json s2.json -o all.json` after `edit` changed the two shards.
std::function<std::vector<std::string>(const fs::path&)> merge_of(std::function<void(json& s1, json& s2)> edit) {
  return [edit](const fs::path& d) {
    json s1 = shard_seed(1), s2 = shard_seed(2);
    edit(s1, s2);
    spit(d / "s1.json", shard_text(s1));
    spit(d / "s2.json", shard_text(s2));
    return std::vector<std::string>{"sim", "merge", "s1.json", "s2.json", "-o", "all.json"};
  };
}

void sim_cases(std::vector<Case>& v) {
  auto add = [&](Case c) { v.push_back(std::move(c)); };

  // ---- merge: every field read is checked, the shards agree and cover 1..N once --------------
  auto merge_case = [&](const char* name, std::function<void(json&, json&)> edit, const char* file, const char* re) {
    add({"merge", name, merge_of(std::move(edit)), 1, file, re, "all.json"});
  };
  merge_case("bout_without_red", [](json&, json& s2) { s2["perBout"][0].erase("red"); }, "s2.json", "bout 1\\.red is missing");
  merge_case("winner_not_a_corner", [](json& s1, json&) { s1["perBout"][0]["winner"] = 5; }, "s1.json", "bout 0\\.winner is 5, not one of red, blue, draw");
  merge_case("motion_and_plain_shards", [](json&, json& s2) {
    json m = {{"contacts", 1}, {"contactSeconds", 0.5}, {"slidingMetres", 0.0}, {"worstContactCm", 0.0}, {"jitter", 100.0},
              {"worstPop", 10.0}, {"meanPop", 5.0}, {"clipStarts", 3}};
    s2["perBout"][0]["motion"] = {{"red", m}, {"blue", m}};
  }, "s2.json", "--motion");
  merge_case("bouts_beyond_int", [](json& s1, json& s2) {
    s1["config"]["bouts"] = 3567587328LL, s2["config"]["bouts"] = 3567587328LL;  // -727379968 as an int
  }, "s1.json", "config\\.bouts is 3567587328, outside 0 \\.\\. 1000000");
  merge_case("count_beyond_limit", [](json& s1, json&) { s1["perBout"][0]["red"]["punches"]["jab"]["thrown"] = 9000000000000000000LL; },
             "s1.json", "bout 0\\.red\\.punches\\.jab\\.thrown is 9000000000000000000, outside");
  merge_case("negative_count", [](json& s1, json&) { s1["perBout"][0]["blue"]["knockdowns"] = -3; }, "s1.json", "bout 0\\.blue\\.knockdowns is -3");
  merge_case("fractional_count", [](json&, json& s2) { s2["perBout"][0]["red"]["hitsTaken"] = 1.5; }, "s2.json", "not a whole number");
  merge_case("unknown_punch", [](json& s1, json&) { s1["perBout"][0]["red"]["punches"]["haymaker"] = s1["perBout"][0]["red"]["punches"]["jab"]; },
             "s1.json", "haymaker");
  merge_case("share_out_of_range", [](json& s1, json&) { s1["perBout"][0]["red"]["intentionShare"]["attack"] = 7; }, "s1.json",
             "intentionShare\\.attack is 7, outside 0 \\.\\. 1");
  merge_case("other_rounds", [](json&, json& s2) { s2["config"]["rounds"] = 2; }, "s2.json", "other settings than s1\\.json: config\\.rounds is 2");
  merge_case("bout_in_the_wrong_shard", [](json&, json& s2) { s2["perBout"][0]["index"] = 0; }, "s2.json", "where bout 1 belongs");
  merge_case("seed_not_the_configs", [](json& s1, json&) { s1["perBout"][0]["seed"] = 99; }, "s1.json", "seed is 99, not config\\.seed \\+ 0");
  merge_case("bout_twice", [](json& s1, json&) { s1["perBout"].push_back(s1["perBout"][0]); }, "s1.json", "holds more than the 1 bouts");
  merge_case("bout_missing", [](json& s1, json&) { s1["perBout"] = json::array(); }, "s1.json", "holds 0 bouts; shard 1/2 of 2 holds 1");
  merge_case("shard_not_k_of_n", [](json&, json& s2) { s2["config"]["shard"] = "2/2x"; }, "s2.json", "config\\.shard is \"2/2x\"");
  merge_case("shards_of_two_batches", [](json&, json& s2) { s2["config"]["shard"] = "2/3"; }, "s2.json", "one of 2 shards");
  merge_case("key_sim_does_not_write", [](json& s1, json&) { s1["perBout"][0]["bonus"] = 1; }, "s1.json", "a key that `ringside sim` does not write");
  merge_case("record_not_an_object", [](json& s1, json&) { s1["perBout"][0] = "bout"; }, "s1.json", "bout 0 is a string, not an object");
  merge_case("config_not_first", [](json& s1, json&) { s1 = json::array({1, 2}); }, "s1.json:1:1", "expected '\\{'");
  add({"merge", "shard_missing", [](const fs::path& d) {
    spit(d / "s1.json", shard_text(shard_seed(1)));
    return std::vector<std::string>{"sim", "merge", "s1.json", "-o", "all.json"};
  }, 1, "s1.json", "shard 2/2 is missing", "all.json"});
  add({"merge", "shard_twice", [](const fs::path& d) {
    spit(d / "s1.json", shard_text(shard_seed(1)));
    spit(d / "s1b.json", shard_text(shard_seed(1)));
    return std::vector<std::string>{"sim", "merge", "s1.json", "s1b.json", "-o", "all.json"};
  }, 1, "s1b.json", "is shard 1/2 again", "all.json"});
  add({"merge", "syntax_error_line_col", [](const fs::path& d) {
    spit(d / "s1.json", shard_text(shard_seed(1)));
    std::string t = shard_text(shard_seed(2));
    const auto at = t.find("\"hitsTaken\": ");
    t.replace(at, 13, "\"hitsTaken\": ,");  // a value missing inside the first record
    spit(d / "s2.json", t);
    return std::vector<std::string>{"sim", "merge", "s1.json", "s2.json", "-o", "all.json"};
  }, 1, "s2.json:", "s2.json:[0-9]+:[0-9]+: error: is not valid JSON", "all.json"});
  add({"merge", "truncated_shard", [](const fs::path& d) {
    spit(d / "s1.json", shard_text(shard_seed(1)));
    const std::string t = shard_text(shard_seed(2));
    spit(d / "s2.json", t.substr(0, t.size() / 2));
    return std::vector<std::string>{"sim", "merge", "s1.json", "s2.json", "-o", "all.json"};
  }, 1, "s2.json:", "ends inside", "all.json"});
  add({"merge", "nested_too_deep", [](const fs::path& d) {
    spit(d / "s1.json", shard_text(shard_seed(1)));
    std::string t = shard_text(shard_seed(2));
    const auto at = t.find("\"rounds\": 1,");
    t.replace(at, 12, "\"rounds\": " + std::string(200000, '['));
    spit(d / "s2.json", t);
    return std::vector<std::string>{"sim", "merge", "s1.json", "s2.json", "-o", "all.json"};
  }, 1, "s2.json:", "nested deeper than 64", "all.json"});
  add({"merge", "garbage_after_the_report", [](const fs::path& d) {
    spit(d / "s1.json", shard_text(shard_seed(1)) + "{}");
    spit(d / "s2.json", shard_text(shard_seed(2)));
    return std::vector<std::string>{"sim", "merge", "s1.json", "s2.json", "-o", "all.json"};
  }, 1, "s1.json:", "more follows the report's end", "all.json"});
  add({"merge", "empty_shard_file", [](const fs::path& d) {
    spit(d / "s1.json", "");
    spit(d / "s2.json", shard_text(shard_seed(2)));
    return std::vector<std::string>{"sim", "merge", "s1.json", "s2.json", "-o", "all.json"};
  }, 1, "s1.json", "is empty", "all.json"});
  add({"merge", "good_shards_merge", merge_of([](json&, json&) {}), 0, "", "", "all.json"});

  // ---- two-outputs: outputs that name one file, outputs that are inputs -----------------------
  add({"two-outputs", "sim_json_and_log_one_file", [](const fs::path&) {
    return sim({"--assets", mini_bout_glb(), "--rounds", "1", "--json", "x.json", "--log", "x.json"});
  }, 2, "", "name the same file", "x.json", true});
  add({"two-outputs", "sim_json_is_save_adjustments_red", [](const fs::path& d) {
    fs::create_directories(d / "learned");
    return sim({"--assets", mini_bout_glb(), "--rounds", "1", "--learn", "--save-adjustments", "learned", "--json", "learned/red.xml"});
  }, 2, "", "name the same file", "learned/red.xml", true});
  add({"two-outputs", "sim_json_is_the_red_profile", [](const fs::path& d) {
    spit(d / "red.xml", slurp(src("annotations/profiles/boxer.xml")));
    return std::vector<std::string>{"sim", "--assets", mini_bout_glb(), "--red", "red.xml", "--rounds", "1", "--json", "red.xml"};
  }, 2, "", "same file", "red.xml", true});
  add({"two-outputs", "sim_log_is_the_asset", [](const fs::path& d) {
    spit(d / "in.glb", slurp(mini_bout_glb()));
    return sim({"--assets", "in.glb", "--rounds", "1", "--log", "in.glb"});
  }, 2, "", "same file", "in.glb", true});
  add({"two-outputs", "merge_output_is_a_shard", [](const fs::path& d) {
    spit(d / "s1.json", shard_text(shard_seed(1)));
    spit(d / "s2.json", shard_text(shard_seed(2)));
    return std::vector<std::string>{"sim", "merge", "s1.json", "s2.json", "-o", "s1.json"};
  }, 2, "", "same file", "s1.json", true});

  // ---- unbounded: rounds and bouts beyond the documented limits are refused at once -----------
  add({"unbounded", "sim_a_billion_rounds", [](const fs::path&) {
    return sim({"--assets", mini_bout_glb(), "--rounds", "1000000000", "--json", "out.json"});
  }, 2, "", "--rounds 1000000000 is more than 15", "out.json", false, 10});
  add({"unbounded", "sim_a_billion_rounds_logged", [](const fs::path&) {
    return sim({"--assets", mini_bout_glb(), "--rounds", "1000000000", "--log", "out.jsonl"});
  }, 2, "", "--rounds", "out.jsonl", false, 10, 1024});
  add({"unbounded", "sim_a_billion_bouts", [](const fs::path&) {
    return sim({"--assets", mini_bout_glb(), "--bouts", "1000000000", "--rounds", "1", "--json", "out.json"});
  }, 2, "", "--bouts 1000000000 is more than 1000000", "out.json", false, 10});
  // Memory flat at any scale: 300 logged bouts (70 MB of log, which the old sim kept in memory) in
  // an address space that holds the process and one bout.
  add({"unbounded", "sim_log_streams_in_flat_memory", [](const fs::path&) {
    return sim({"--assets", mini_bout_glb(), "--bouts", "300", "--rounds", "1", "-q", "--json", "out.json", "--log", "out.jsonl"});
  }, 0, "", "", "out.jsonl", false, 120, 192});
  add({"unbounded", "sim_bouts_times_rounds", [](const fs::path&) {
    return sim({"--assets", mini_bout_glb(), "--bouts", "300000", "--rounds", "15", "--json", "out.json"});
  }, 2, "", "--bouts x --rounds is 4500000", "out.json", false, 10});

  // ---- wrap: values that wrapped or were taken for nothing ------------------------------------
  auto wrap = [&](const char* name, std::vector<std::string> extra, const char* re, const char* output = "out.json") {
    add({"wrap", name, [extra](const fs::path&) { return sim(extra); }, 2, "", re, output, false, 10});
  };
  wrap("sim_shard_trailing_text", {"--assets", mini_bout_glb(), "--rounds", "1", "--shard", "1/2x", "--json", "out.json"}, "--shard takes K/N");
  wrap("sim_shard_zero_of_zero", {"--assets", mini_bout_glb(), "--rounds", "1", "--shard", "0/0", "--json", "out.json"}, "--shard takes K/N");
  wrap("sim_shard_beyond_int", {"--assets", mini_bout_glb(), "--rounds", "1", "--shard", "1/4294967297", "--json", "out.json"}, "--shard takes K/N");
  wrap("sim_json_empty", {"--assets", mini_bout_glb(), "--rounds", "1", "--json", ""}, "--json names no file", "");
  wrap("sim_log_empty", {"--assets", mini_bout_glb(), "--rounds", "1", "--log", "", "--json", "out.json"}, "--log names no file");
  wrap("sim_bouts_beyond_int", {"--assets", mini_bout_glb(), "--rounds", "1", "--bouts", "4294967297", "--json", "out.json"}, "--bouts");
  wrap("sim_rounds_beyond_int", {"--assets", mini_bout_glb(), "--rounds", "4294967297", "--json", "out.json"}, "--rounds");
  wrap("sim_seed_negative", {"--assets", mini_bout_glb(), "--rounds", "1", "--bouts", "2", "--seed", "-1", "--json", "out.json"}, "--seed");
  wrap("sim_seed_negative_beyond_the_bouts", {"--assets", mini_bout_glb(), "--rounds", "1", "--bouts", "2", "--seed", "-100", "--json", "out.json"},
       "--seed");
  add({"wrap", "merge_output_empty", [](const fs::path& d) {
    spit(d / "s1.json", shard_text(shard_seed(1)));
    spit(d / "s2.json", shard_text(shard_seed(2)));
    return std::vector<std::string>{"sim", "merge", "s1.json", "s2.json", "-o", ""};
  }, 2, "", "-o names no file", "", false, 10});
}
