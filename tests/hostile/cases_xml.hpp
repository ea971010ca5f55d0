// Hostile cases of issue 24: slow-xml, causes, lint-load (included by hostile.cpp, inside its namespace, after its helpers).
#pragma once

// The shipped boxer profile with `from` replaced by `to`.
std::string profile_with(const std::string& from, const std::string& to) {
  return replace_all(slurp(src("annotations/profiles/boxer.xml")), from, to);
}

// An intention tree whose every path tests `conditions` conditions: a chain (each else leads on),
// or a complete binary tree (`balanced`), the six conditions in turn.
std::string tree_xml(int conditions, bool balanced) {
  static const char* const names[] = {"facing", "threatened", "near_ropes", "tired", "in_range", "opening"};
  std::string s;
  std::function<void(int)> node = [&](int level) {
    if (level == conditions) {
      s += "<intention name=\"attack\"/>";
      return;
    }
    s += "<if condition=\"" + std::string(names[level % 6]) + "\">\n<then>";
    if (balanced) node(level + 1);
    else s += "<intention name=\"defend\"/>";
    s += "</then>\n<else>";
    node(level + 1);
    s += "</else>\n</if>";
  };
  node(0);
  return "<?xml version=\"1.0\"?>\n<intentionTree version=\"1\">\n" + s + "\n</intentionTree>\n";
}

// A profile with `n` <adjustment> elements, all of one condition.
std::string profile_with_adjustments(int n) {
  std::string a = "<adjustments>\n";
  for (int i = 0; i < n; ++i) a += "    <adjustment condition=\"facing\" alpha=\"1\"/>\n";
  return profile_with("</profile>", a + "  </adjustments>\n</profile>");
}

// `ringside sim` on the mini bout with in.xml as the red corner's profile.
std::vector<std::string> sim_red_in_xml() {
  return {"sim", "--assets", src("tests/data/bout/mini_bout.glb"), "--red", "in.xml", "--blue",
          src("annotations/profiles/puncher.xml"), "--json", "out.json"};
}

void xml_cases(std::vector<Case>& v) {
  auto add = [&](Case c) { v.push_back(std::move(c)); };
  const std::vector<std::string> lint_in{"lint", "in.xml"};

  // ---- slow-xml: every count libxml2 or the schemas could spend more than linear time on is bounded
  // before libxml2 sees the text (docs/reliability.md, "Annotation XML is bounded").
  for (const std::string cmd : {"lint", "sim"}) {
    add({"slow-xml", cmd + "_profile_100000_duplicate_adjustments", [cmd](const fs::path& d) {
      spit(d / "in.xml", profile_with_adjustments(100000));  // 4.2 MB; xs:unique took 29-39 s
      if (cmd == "lint") return std::vector<std::string>{"lint", "in.xml"};
      return sim_red_in_xml();
    }, 1, "in.xml:", "more than 64 <adjustment> elements in a <profile> document", cmd == "sim" ? "out.json" : "", false, 5, 1024});
  }
  add({"slow-xml", "profile_64_duplicate_adjustments_under_the_limit", [](const fs::path& d) {
    spit(d / "in.xml", profile_with_adjustments(64));  // refused by the schema, quickly
    return std::vector<std::string>{"lint", "in.xml"};
  }, 1, "in.xml:", "oneAdjustmentPerCondition", "", false, 3, 1024});
  add({"slow-xml", "profile_257_elements", [](const fs::path& d) {
    std::string extra;
    for (int i = 0; i < 250; ++i) extra += "<description>x</description>\n";
    spit(d / "in.xml", profile_with("<description>", extra + "<description>"));
    return std::vector<std::string>{"lint", "in.xml"};
  }, 1, "in.xml:", "more than 256 elements in a <profile> document", "", false, 3, 1024});
  add({"slow-xml", "tree_4094_elements_just_under_the_limit", [](const fs::path& d) {
    spit(d / "in.xml", tree_xml(10, true));  // 1,023 conditions, 10 deep: lint passes (warnings only)
    return std::vector<std::string>{"lint", "in.xml"};
  }, 0, "", "", "", false, 5, 1024});
  add({"slow-xml", "tree_8190_elements", [](const fs::path& d) {
    spit(d / "in.xml", tree_xml(11, true));
    return std::vector<std::string>{"lint", "in.xml"};
  }, 1, "in.xml:", "more than 4096 elements in a <intentionTree> document", "", false, 3, 1024});
  add({"slow-xml", "repertoire_30000_elements", [](const fs::path& d) {
    std::string s = "<?xml version=\"1.0\"?>\n<repertoire version=\"1\" manifest=\"takes.xml\">\n";
    for (int i = 0; i < 10000; ++i)
      s += "<clip id=\"c" + std::to_string(i) + "\" action=\"jab\" take=\"t\" start=\"0\" end=\"1\"><attribute name=\"a\" weight=\"1\"/><note>n</note></clip>\n";
    spit(d / "in.xml", s + "</repertoire>\n");
    return std::vector<std::string>{"lint", "in.xml"};
  }, 1, "in.xml:", "more than 20000 elements in a <repertoire> document", "", false, 3, 1024});
  add({"slow-xml", "manifest_1000000_takes", [](const fs::path& d) {
    std::string s = "<?xml version=\"1.0\"?>\n<takes version=\"1\">\n";
    for (int i = 0; i < 1000000; ++i) s += "<take id=\"t\"/>\n";
    spit(d / "in.xml", s + "</takes>\n");
    return std::vector<std::string>{"lint", "in.xml"};
  }, 1, "in.xml:1003:1:", "more than 1000 <take> elements in a <takes> document", "", false, 3, 1024});
  add({"slow-xml", "manifest_1000_duplicate_takes_under_the_limit", [](const fs::path& d) {
    std::string s = "<?xml version=\"1.0\"?>\n<takes version=\"1\">\n";
    for (int i = 0; i < 1000; ++i) s += "<take id=\"t\"/>\n";  // xs:unique's 500,000 pairs: refused by the schema, quickly
    spit(d / "in.xml", s + "</takes>\n");
    return std::vector<std::string>{"lint", "in.xml"};
  }, 1, "in.xml:", "takeId", "", false, 3, 1024});
  add({"slow-xml", "manifest_4001_elements", [](const fs::path& d) {
    std::string s = "<?xml version=\"1.0\"?>\n<takes version=\"1\">\n<take id=\"t\">\n";
    for (int i = 0; i < 4000; ++i) s += "<source/>\n";
    spit(d / "in.xml", s + "</take>\n</takes>\n");
    return std::vector<std::string>{"lint", "in.xml"};
  }, 1, "in.xml:4002:1:", "more than 4000 elements in a <takes> document", "", false, 3, 1024});
  add({"slow-xml", "repertoire_derivation_chain_of_19990_clips", [](const fs::path& d) {
    // Lint followed each derived clip's chain to its end with a linear lookup per step: cubic,
    // 4,000 clips took 49 s. Now each chain is followed once.
    std::string s = "<?xml version=\"1.0\"?>\n<repertoire version=\"1\" manifest=\"takes.xml\">\n"
                    "<clip id=\"c0\" action=\"jab\" take=\"t\" start=\"0\" end=\"1\"/>\n";
    for (int i = 1; i < 19990; ++i)
      s += "<derivedClip id=\"c" + std::to_string(i) + "\" from=\"c" + std::to_string(i - 1) + "\" action=\"jab\" method=\"mirror\"/>\n";
    spit(d / "in.xml", s + "</repertoire>\n");
    return std::vector<std::string>{"lint", "in.xml"};
  }, 1, "in.xml:2:", "cannot use the take manifest", "", false, 3, 1024});
  add({"slow-xml", "nested_100000_deep", [](const fs::path& d) {
    std::string s = "<?xml version=\"1.0\"?>\n<profile>";
    for (int i = 0; i < 100000; ++i) s += "<a>";
    spit(d / "in.xml", s + "\n");
    return std::vector<std::string>{"lint", "in.xml"};
  }, 1, "in.xml:2:", "nested more than 40 deep", "", false, 3, 1024});
  add({"slow-xml", "tree_41_deep_refused_by_the_limit", [](const fs::path& d) {
    spit(d / "in.xml", tree_xml(20, false));  // 20 conditions: 42 levels of elements
    return std::vector<std::string>{"lint", "in.xml"};
  }, 1, "in.xml:", "nested more than 40 deep", "", false, 3, 1024});
  add({"slow-xml", "tree_40_deep_under_the_limit", [](const fs::path& d) {
    spit(d / "in.xml", tree_xml(19, false));  // 40 levels: parsed, refused for what it is (too deep to walk)
    return std::vector<std::string>{"lint", "in.xml"};
  }, 1, "in.xml:", "deeper than the runtime walks", "", false, 3, 1024});
  add({"slow-xml", "attribute_value_over_64_kib", [](const fs::path& d) {
    spit(d / "in.xml", profile_with("name=\"Boxer\"", "name=\"" + std::string(65537, 'B') + "\""));
    return std::vector<std::string>{"lint", "in.xml"};
  }, 1, "in.xml:4:", "attribute value longer than 64 KiB", "", false, 3, 1024});
  add({"slow-xml", "attribute_value_of_60_kib_passes", [](const fs::path& d) {
    spit(d / "in.xml", profile_with("name=\"Boxer\"", "name=\"" + std::string(60000, 'B') + "\""));
    return std::vector<std::string>{"lint", "in.xml"};
  }, 0, "", "", "", false, 3, 1024});
  add({"slow-xml", "text_over_64_kib", [](const fs::path& d) {
    spit(d / "in.xml", profile_with("Well rounded", std::string(70000, 'w')));
    return std::vector<std::string>{"lint", "in.xml"};
  }, 1, "in.xml:5:", "text longer than 64 KiB", "", false, 3, 1024});
  add({"slow-xml", "text_of_60_kib_passes", [](const fs::path& d) {
    spit(d / "in.xml", profile_with("Well rounded", std::string(60000, 'w')));
    return std::vector<std::string>{"lint", "in.xml"};
  }, 0, "", "", "", false, 3, 1024});
  add({"slow-xml", "doctype_entities_multiplied", [](const fs::path& d) {
    std::string s = "<?xml version=\"1.0\"?>\n<!DOCTYPE profile [\n<!ENTITY a \"aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa\">\n";
    for (int i = 1; i < 12; ++i) {
      std::string e = "<!ENTITY " + std::string(1, char('a' + i)) + " \"";
      for (int k = 0; k < 10; ++k) e += "&" + std::string(1, char('a' + i - 1)) + ";";
      s += e + "\">\n";
    }
    s += "]>\n";
    // 42 x 10^11 characters once xml_text() expands the description.
    spit(d / "in.xml", replace_all(profile_with("Well rounded", "&l;"), "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n", s));
    return std::vector<std::string>{"lint", "in.xml"};
  }, 1, "in.xml:2:1:", "document type declaration", "", false, 3, 1024});

  // ---- causes: XML that does not parse is refused at libxml2's line:col by every loader, not as
  // "is not a profile (root element <>)".
  struct Broken {
    std::string name, expect;
    std::function<std::string()> text;
  };
  const std::vector<Broken> broken = {
      {"duplicate_attribute", "in.xml:4:[0-9]+: error: XML: Attribute name redefined",
       [] { return profile_with("name=\"Boxer\"", "name=\"Boxer\" name=\"Again\""); }},
      {"nul_byte", "in.xml:6:[0-9]+: error: XML: ", [] { return profile_with("<skill>0.8", std::string("<skill>0") + '\0' + ".8"); }},
      {"truncated", "in.xml:[0-9]+:[0-9]+: error: XML: ", [] {
         const std::string p = slurp(src("annotations/profiles/boxer.xml"));
         return p.substr(0, p.size() / 2);
       }},
      {"too_deep", "in.xml:[0-9]+:[0-9]+: error: elements nested more than 40 deep", [] {
         std::string deep;
         for (int i = 0; i < 300; ++i) deep += "<x>";
         return profile_with("<skill>", deep + "<skill>");
       }},
  };
  for (const auto& b : broken) {
    add({"causes", "sim_profile_" + b.name, [b](const fs::path& d) {
      spit(d / "in.xml", b.text());
      return sim_red_in_xml();
    }, 1, "in.xml:", b.expect, "out.json", false, 10, 1536});
    add({"causes", "lint_profile_" + b.name, [b](const fs::path& d) {
      spit(d / "in.xml", b.text());
      return std::vector<std::string>{"lint", "in.xml"};
    }, 1, "in.xml:", b.expect, "", false, 5, 1024});
  }
  add({"causes", "sim_tree_duplicate_attribute", [](const fs::path& d) {
    spit(d / "in.xml", replace_all(slurp(src("annotations/intention_tree.xml")), "<intentionTree version=\"1\">",
                                   "<intentionTree version=\"1\" version=\"2\">"));
    return sim({"--assets", src("tests/data/bout/mini_bout.glb"), "--tree", "in.xml", "--json", "out.json"});
  }, 1, "in.xml:8:", "in.xml:8:[0-9]+: error: XML: Attribute version redefined", "out.json", false, 10, 1536});
  add({"causes", "sim_tuning_truncated", [](const fs::path& d) {
    const std::string t = slurp(src("annotations/tuning.xml"));
    spit(d / "in.xml", t.substr(0, t.size() / 2));
    return sim({"--assets", src("tests/data/bout/mini_bout.glb"), "--tuning", "in.xml", "--json", "out.json"});
  }, 1, "in.xml:", "in.xml:[0-9]+:[0-9]+: error: XML: ", "out.json", false, 10, 1536});
  add({"causes", "pack_repertoire_nul_byte", [](const fs::path& d) {
    spit(d / "mini_take.bvh", mini_bvh());
    copy_mini_pack(d, "mini_take.bvh");
    spit(d / "rep.xml", replace_all(slurp(d / "rep.xml"), "<repertoire", std::string("<repertoire\0", 12)));
    return std::vector<std::string>{"pack", "--repertoire", "rep.xml", "-o", "out.glb"};
  }, 1, "rep.xml:2:", "rep.xml:2:[0-9]+: error: XML: ", "out.glb", false, 10, 1536});
  add({"causes", "sim_other_kind_still_named", [](const fs::path& d) {
    spit(d / "in.xml", slurp(src("annotations/intention_tree.xml")));
    return sim_red_in_xml();
  }, 1, "in.xml: error: is not a profile", "root element <intentionTree>", "out.json", false, 10, 1536});

  // ---- lint-load: lint and load run one path (tools/annotations/runtime_forms.cpp), so a file lint
  // passes is one sim loads, and what sim refuses lint reports at its line:col.
  add({"lint-load", "lint_tree_17_conditions_deep", [](const fs::path& d) {
    spit(d / "in.xml", tree_xml(17, false));
    return std::vector<std::string>{"lint", "in.xml"};
  }, 1, "in.xml:", "in.xml:[0-9]+:[0-9]+: error: the tree is deeper than the runtime walks", "", false, 5, 1024});
  add({"lint-load", "sim_tree_17_conditions_deep", [](const fs::path& d) {
    spit(d / "in.xml", tree_xml(17, false));
    return sim({"--assets", src("tests/data/bout/mini_bout.glb"), "--tree", "in.xml", "--json", "out.json"});
  }, 1, "in.xml:", "in.xml:[0-9]+:[0-9]+: error: the tree is deeper than the runtime walks", "out.json", false, 10, 1536});
  add({"lint-load", "lint_tree_16_conditions_deep_passes", [](const fs::path& d) {
    spit(d / "in.xml", tree_xml(16, false));
    return std::vector<std::string>{"lint", "in.xml"};
  }, 0, "", "", "", false, 5, 1024});
  add({"lint-load", "sim_tree_16_conditions_deep_runs", [](const fs::path& d) {
    spit(d / "in.xml", tree_xml(16, false));
    return sim({"--assets", src("tests/data/bout/mini_bout.glb"), "--tree", "in.xml", "--rounds", "1", "--json", "out.json"});
  }, 0, "", "", "out.json", false, 30, 1536});
  // Profiles the schema and the old lint let through and the runtime refused: its numbers are floats,
  // and xs:double admits NaN and INF.
  const std::vector<std::tuple<std::string, std::string, std::string, std::string>> profiles = {
      {"energy_max_1e39", "max=\"100\"", "max=\"1e39\"", "in.xml:9:"},
      {"energy_start_nan", "start=\"100\"", "start=\"NaN\"", "in.xml:9:"},
      {"move_drain_1e39", "moveDrainPerSecond=\"0.5\"", "moveDrainPerSecond=\"1e39\"", "in.xml:9:"},
      {"punch_drain_1e39", "punchDrain=\"1.2\"", "punchDrain=\"1e39\"", "in.xml:9:"},
      {"rest_recovery_1e39", "restRecoveryPerSecond=\"2.0\"", "restRecoveryPerSecond=\"1e39\"", "in.xml:9:"},
      {"land_boost_1e39", "landBoost=\"3.0\"", "landBoost=\"1e39\"", "in.xml:10:"},
      {"skill_nan", "<skill>0.8</skill>", "<skill>NaN</skill>", "in.xml:6:"},
      {"style_nan", "<style>0.5</style>", "<style>NaN</style>", "in.xml:7:"},
      {"strength_nan", "<strength>0.6</strength>", "<strength>NaN</strength>", "in.xml:8:"},
      {"adjustment_alpha_1e-50", "</profile>", "<adjustments><adjustment condition=\"facing\" alpha=\"1e-50\"/></adjustments>\n</profile>", "in.xml:14:"},
      {"adjustment_alpha_1e39", "</profile>", "<adjustments><adjustment condition=\"facing\" alpha=\"1e39\"/></adjustments>\n</profile>", "in.xml:14:"},
      {"learning_min_alpha_1e-50", "</profile>", "<learning rewardStep=\"0.1\" punishStep=\"0.1\" minAlpha=\"1e-50\" maxAlpha=\"10\"/>\n</profile>", "in.xml:14:"},
      {"learning_reward_step_1e39", "</profile>", "<learning rewardStep=\"1e39\" punishStep=\"0.1\" minAlpha=\"0.1\" maxAlpha=\"10\"/>\n</profile>", "in.xml:14:"},
      {"learning_max_alpha_1e39", "</profile>", "<learning rewardStep=\"0.1\" punishStep=\"0.1\" minAlpha=\"0.1\" maxAlpha=\"1e39\"/>\n</profile>", "in.xml:14:"},
  };
  for (const auto& [name, from, to, where] : profiles) {
    add({"lint-load", "lint_profile_" + name, [from = from, to = to](const fs::path& d) {
      spit(d / "in.xml", profile_with(from, to));
      return std::vector<std::string>{"lint", "in.xml"};
    }, 1, where, "", "", false, 5, 1024});
    add({"lint-load", "sim_profile_" + name, [from = from, to = to](const fs::path& d) {
      spit(d / "in.xml", profile_with(from, to));
      return sim_red_in_xml();
    }, 1, where, "", "out.json", false, 10, 1536});
  }
  for (const std::string cmd : {"lint", "sim"}) {
    add({"lint-load", cmd + "_tuning_shares_over_1_5_as_floats", [cmd](const fs::path& d) {
      // 0.85 x 1.5 + 0.225 is 1.5 in doubles (the old lint) and 1.5000001 in the runtime's floats.
      spit(d / "in.xml", std::regex_replace(slurp(src("annotations/tuning.xml")), std::regex("combinationShare=\"[^\"]*\" stepOutShare=\"[^\"]*\""),
                                            "combinationShare=\"0.85\" stepOutShare=\"0.225\""));
      if (cmd == "lint") return std::vector<std::string>{"lint", "in.xml"};
      return sim({"--assets", src("tests/data/bout/mini_bout.glb"), "--tuning", "in.xml", "--json", "out.json"});
    }, 1, "in.xml:41:", "in the runtime's floats, over 1.5", cmd == "sim" ? "out.json" : "", false, 10, 1536});
  }
  add({"lint-load", "lint_tuning_ramp_ends_equal_as_floats", [](const fs::path& d) {
    const std::string t = slurp(src("annotations/tuning.xml"));
    spit(d / "in.xml", std::regex_replace(t, std::regex("<facingDeg full=\"[^\"]*\" zero=\"[^\"]*\""),
                                          "<facingDeg full=\"10.0000001\" zero=\"10.0000002\""));
    return std::vector<std::string>{"lint", "in.xml"};
  }, 1, "in.xml:", "ramp facingDeg: full and zero", "", false, 5, 1024});
}
