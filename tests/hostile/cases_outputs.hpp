// Hostile cases of issue 24: shell, links, output-is-input, two-outputs, partial, wrap, nan, root (included by hostile.cpp, inside its namespace, after its helpers).
#pragma once

// `ringside bout` headless on the mini asset with the project's profiles, tree and tuning: 3 small
// frames into fr, then `extra`.
std::vector<std::string> bout_frames(std::vector<std::string> extra) {
  std::vector<std::string> a{"bout", "--assets", src("tests/data/bout/mini_bout.glb"), "--red", src("annotations/profiles/boxer.xml"),
                             "--blue", src("annotations/profiles/puncher.xml"), "--tree", src("annotations/intention_tree.xml"),
                             "--tuning", src("annotations/tuning.xml"), "--headless", "--size", "64x64", "--frames", "3", "-q"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}
// `args` with `option`'s value replaced (an option given twice is a different usage error).
std::vector<std::string> with(std::vector<std::string> args, const std::string& option, const std::string& value) {
  for (size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == option) args[i + 1] = value;
  return args;
}

// PATH as the hostile runner found it: each --video case sets its own and the next one restores it.
const std::string& original_path() {
  static const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "/usr/bin:/bin";
  return path;
}
bool ffmpeg_installed() {
  std::string dirs = original_path();
  for (size_t from = 0; from <= dirs.size();) {
    const size_t colon = std::min(dirs.find(':', from), dirs.size());
    if (access((dirs.substr(from, colon - from) + "/ffmpeg").c_str(), X_OK) == 0) return true;
    from = colon + 1;
  }
  return false;
}
// A stand-in ffmpeg first on PATH (dir/bin/ffmpeg): it accepts only what a shell-free caller
// passes (its argument vector intact: "frame_%05d.png" read in its working folder, which holds the
// frames, and an output "file:/ABSOLUTE"), and writes that file.
void fake_ffmpeg(const fs::path& dir) {
  fs::create_directories(dir / "bin");
  spit(dir / "bin" / "ffmpeg",
       "#!/bin/sh\n"
       "for last; do :; done\n"
       "pattern=no; for a; do [ \"$a\" = frame_%05d.png ] && pattern=yes; done\n"
       "[ $pattern = yes ] || { echo \"fake ffmpeg: no argument frame_%05d.png\" >&2; exit 7; }\n"
       "[ -f frame_00000.png ] && [ -f frame_00002.png ] || { echo \"fake ffmpeg: no frames in $(pwd)\" >&2; exit 8; }\n"
       "case \"$last\" in file:/*) ;; *) echo \"fake ffmpeg: output not file:/...: $last\" >&2; exit 9;; esac\n"
       "printf 'an mp4' > \"${last#file:}\"\n");
  fs::permissions(dir / "bin" / "ffmpeg", fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec);
  setenv("PATH", ((dir / "bin").string() + ":" + original_path()).c_str(), 1);
}
void real_path() { setenv("PATH", original_path().c_str(), 1); }

// The take, with frame 2's first rotation value (the Hips' Zrotation) replaced by `value`.
std::string bvh_rotation(const std::string& value) {
  return replace_all(good_bvh(), "0 95 1 0 5 0", "0 95 1 " + value + " 5 0");
}

void outputs_cases(std::vector<Case>& v) {
  auto add = [&](Case c) { v.push_back(std::move(c)); };
  const std::string mini = src("tests/data/bout/mini_bout.glb");

  // ---- shell: names reach ffmpeg as arguments, never through a shell --------------------------------
  add({"shell", "video_quote_and_dollar_in_the_name", [](const fs::path& d) {
    fake_ffmpeg(d);
    return bout_frames({"--out", "fr", "--video", "v'$(touch pwned)'.mp4"});
  }, 0, "", "", "v'$(touch pwned)'.mp4"});
  add({"shell", "video_folder_with_quote_percent_and_colon", [](const fs::path& d) {
    fake_ffmpeg(d);
    return bout_frames({"--out", "q'%d:x", "--video", "file:v.mp4"});
  }, 0, "", "", "file:v.mp4"});
  add({"shell", "video_semicolon_in_the_out_folder", [](const fs::path& d) {
    fake_ffmpeg(d);
    return bout_frames({"--out", "a;b", "--video", "v.mp4"});
  }, 0, "", "", "a;b/frame_00002.png"});
  // An empty PATH entry is the working folder (as for execvp): ffmpeg is found there, and run by an
  // absolute name although it starts in the frames' folder.
  add({"shell", "ffmpeg_in_an_empty_path_entry", [](const fs::path& d) {
    fake_ffmpeg(d);
    fs::copy_file(d / "bin" / "ffmpeg", d / "ffmpeg");
    setenv("PATH", (":" + original_path()).c_str(), 1);
    return bout_frames({"--out", "fr", "--video", "v.mp4"});
  }, 0, "", "", "v.mp4"});
  add({"shell", "ffmpeg_fails_nothing_left", [](const fs::path& d) {
    fake_ffmpeg(d);
    spit(d / "bin" / "ffmpeg", "#!/bin/sh\necho 'Unknown encoder libx264' >&2\nexit 1\n");
    return bout_frames({"--out", "fr", "--video", "v.mp4"});
  }, 3, "v.mp4", "libx264", "fr"});
  // With the machine's own ffmpeg (or none): a quote and a '%' in the folder's name.
  if (ffmpeg_installed()) {
    add({"shell", "real_ffmpeg_quote_and_percent", [](const fs::path&) {
      real_path();
      return bout_frames({"--out", "it's 100%", "--video", "it's 100%.mp4"});
    }, 0, "", "", "it's 100%.mp4", false, 60});
  } else {
    add({"shell", "no_ffmpeg_says_so_and_keeps_the_frames", [](const fs::path&) {
      real_path();
      return bout_frames({"--out", "it's 100%", "--video", "v.mp4"});
    }, 3, "", "ffmpeg is not installed.*the PNG frames are in it's 100%", "v.mp4"});
  }

  // ---- links: planted where an output or its temporary goes: refused, never followed -----------
  add({"links", "frame_is_a_symlink", [](const fs::path& d) {
    real_path();
    spit(d / "victim", "precious\n");
    fs::create_directories(d / "fr");
    fs::create_symlink("../victim", d / "fr" / "frame_00001.png");
    return bout_frames({"--out", "fr"});
  }, 2, "fr/frame_00001.png", "symbolic link", "victim", true});
  add({"links", "out_folder_is_a_symlink", [](const fs::path& d) {
    fs::create_directories(d / "elsewhere");
    fs::create_symlink("elsewhere", d / "fr");
    return bout_frames({"--out", "fr"});
  }, 2, "fr", "symbolic link", "elsewhere/frame_00000.png"});
  // OpenEXR wrote FRAME.tmp by name, following a link planted there.
  add({"links", "exr_temporary_is_a_symlink", [](const fs::path& d) {
    spit(d / "victim", "precious\n");
    fs::create_directories(d / "fr");
    fs::create_symlink("../victim", d / "fr" / "frame_00000.exr.tmp");
    return bout_frames({"--out", "fr", "--exr"});
  }, 0, "", "", "victim", true});
  add({"links", "export_is_a_symlink", [](const fs::path& d) {
    spit(d / "victim", "precious\n");
    fs::create_symlink("victim", d / "r.glb");
    return bout_frames({"--out", "fr", "--export", "r.glb"});
  }, 2, "r.glb", "symbolic link", "fr"});
  add({"links", "clean_plot_is_a_symlink", [](const fs::path& d) {
    spit(d / "in.glb", slurp(g_take_glb));
    spit(d / "victim", "precious\n");
    fs::create_symlink("victim", d / "p.png");
    return std::vector<std::string>{"clean", "in.glb", "-o", "out.glb", "--plot", "p.png"};
  }, 2, "p.png", "symbolic link", "out.glb"});
  add({"links", "innocent_exr_frames", [](const fs::path&) { return bout_frames({"--out", "fr", "--exr"}); },
       0, "", "", "fr/frame_00002.exr"});

  // ---- output-is-input ------------------------------------------------------------------------
  add({"output-is-input", "bout_export_onto_the_red_profile", [](const fs::path& d) {
    spit(d / "red.xml", slurp(src("annotations/profiles/boxer.xml")));
    return with(bout_frames({"--out", "fr", "--export", "red.xml"}), "--red", "red.xml");
  }, 2, "red.xml", "same file", "red.xml", true});
  add({"output-is-input", "bout_video_onto_the_assets", [](const fs::path& d) {
    spit(d / "in.glb", slurp(src("tests/data/bout/mini_bout.glb")));
    return with(bout_frames({"--out", "fr", "--video", "in.glb"}), "--assets", "in.glb");
  }, 2, "in.glb", "same file", "in.glb", true});
  add({"output-is-input", "bout_frame_onto_the_tuning", [](const fs::path& d) {
    fs::create_directories(d / "fr");
    spit(d / "fr" / "frame_00001.png", slurp(src("annotations/tuning.xml")));
    return with(bout_frames({"--out", "fr"}), "--tuning", "fr/frame_00001.png");
  }, 2, "fr/frame_00001.png", "frames", "fr/frame_00001.png", true});
  add({"output-is-input", "bout_export_onto_dev_null", [](const fs::path&) {
    return bout_frames({"--out", "fr", "--export", "/dev/null"});
  }, 2, "/dev/null", "not a regular file", "fr"});
  add({"output-is-input", "clean_output_onto_the_repertoire", [](const fs::path& d) {
    spit(d / "in.glb", slurp(g_human_glb));  // a take of the mini manifest, which is beside it
    spit(d / "mini_take.bvh", mini_bvh());
    copy_mini_pack(d, "mini_take.bvh");
    return std::vector<std::string>{"clean", "in.glb", "-o", "rep.xml", "--repertoire", "rep.xml"};
  }, 2, "rep.xml", "same file", "rep.xml", true});
  add({"output-is-input", "segment_output_onto_the_repertoire", [](const fs::path& d) {
    spit(d / "in.glb", slurp(g_human_glb));  // a take of the mini manifest, which is beside it
    spit(d / "mini_take.bvh", mini_bvh());
    copy_mini_pack(d, "mini_take.bvh");
    return std::vector<std::string>{"segment", "in.glb", "--repertoire", "rep.xml", "-o", "rep.xml"};
  }, 2, "rep.xml", "same file", "rep.xml", true});
  add({"output-is-input", "bout_out_is_dev_null", [](const fs::path&) { return bout_frames({"--out", "/dev/null"}); },
       2, "/dev/null", "not a folder", ""});
  add({"output-is-input", "pack_output_onto_its_manifest", [](const fs::path& d) {
    spit(d / "mini_take.bvh", mini_bvh());
    copy_mini_pack(d, "mini_take.bvh");
    return std::vector<std::string>{"pack", "--repertoire", "rep.xml", "--spacing-mm", "30", "-q", "-o", "mini_takes.xml"};
  }, 2, "mini_takes.xml", "same file", "mini_takes.xml", true, 60});
  add({"output-is-input", "pack_output_onto_a_take", [](const fs::path& d) {
    spit(d / "mini_take.bvh", mini_bvh());
    copy_mini_pack(d, "mini_take.bvh");
    return std::vector<std::string>{"pack", "--repertoire", "rep.xml", "--spacing-mm", "30", "-q", "-o", "mini_take.bvh"};
  }, 2, "mini_take.bvh", "same file", "mini_take.bvh", true, 60});
  add({"output-is-input", "innocent_export_beside_the_inputs", [](const fs::path& d) {
    spit(d / "red.xml", slurp(src("annotations/profiles/boxer.xml")));
    return with(bout_frames({"--out", "fr", "--export", "r.glb"}), "--red", "red.xml");
  }, 0, "", "", "r.glb"});

  // ---- two-outputs: two options naming one file --------------------------------------------------
  add({"two-outputs", "clean_output_and_plot", [](const fs::path& d) {
    spit(d / "in.glb", slurp(g_take_glb));
    return std::vector<std::string>{"clean", "in.glb", "-o", "out.glb", "--plot", "./out.glb"};
  }, 2, "", "name the same file", "out.glb"});
  add({"two-outputs", "simplify_output_and_report", [](const fs::path& d) {
    spit(d / "in.glb", slurp(g_take_glb));
    return std::vector<std::string>{"simplify", "in.glb", "-o", "out.glb", "--report", "out.glb"};
  }, 2, "", "name the same file", "out.glb"});
  add({"two-outputs", "bout_export_and_video", [](const fs::path&) {
    return bout_frames({"--out", "fr", "--export", "v.glb", "--video", "v.glb"});
  }, 2, "", "name the same file", "fr"});
  add({"two-outputs", "bout_export_is_a_frame", [](const fs::path&) {
    return bout_frames({"--out", "fr", "--export", "fr/frame_00002.png"});
  }, 2, "fr/frame_00002.png", "frames", "fr"});
  add({"two-outputs", "innocent_clean_output_and_plot", [](const fs::path& d) {
    spit(d / "in.glb", slurp(g_take_glb));
    return std::vector<std::string>{"clean", "in.glb", "-o", "out.glb", "--plot", "out.png"};
  }, 0, "", "", "out.png"});

  // ---- partial: a failure after some work leaves nothing ------------------------------------------
  add({"partial", "export_into_a_missing_folder", [](const fs::path&) {
    return bout_frames({"--out", "fr", "--export", "nodir/r.glb"});
  }, 3, "nodir/r.glb", "", "fr"});
  add({"partial", "export_to_dev_full", [](const fs::path&) {
    return bout_frames({"--out", "fr", "--export", "/dev/full"});
  }, 2, "/dev/full", "", "fr"});
  add({"partial", "video_with_exr", [](const fs::path&) {
    return bout_frames({"--out", "fr", "--exr", "--video", "v.mp4"});
  }, 2, "", "--exr", "fr"});
  add({"partial", "earlier_frame_unchanged_on_failure", [](const fs::path& d) {
    fs::create_directories(d / "fr");
    spit(d / "fr" / "frame_00000.png", "an earlier run's frame\n");
    return bout_frames({"--out", "fr", "--export", "nodir/r.glb"});
  }, 3, "nodir/r.glb", "", "fr/frame_00000.png", true});
  add({"partial", "clean_plot_to_1e9", [](const fs::path& d) {
    spit(d / "in.glb", slurp(g_take_glb));
    return std::vector<std::string>{"clean", "in.glb", "-o", "out.glb", "--plot", "p.png", "--plot-to", "1e9"};
  }, 2, "", "--plot", "out.glb"});
  add({"partial", "clean_existing_output_kept_when_the_plot_fails", [](const fs::path& d) {
    spit(d / "in.glb", slurp(g_take_glb));
    return std::vector<std::string>{"clean", "in.glb", "-o", "out.glb", "--plot", "nodir/p.png"};
  }, 3, "nodir/p.png", "", "out.glb", true});
  add({"partial", "innocent_frames_and_export", [](const fs::path&) {
    return bout_frames({"--out", "fr", "--export", "r.glb"});
  }, 0, "", "", "r.glb"});

  // ---- unbounded: bout's frames -------------------------------------------------------------------
  add({"unbounded", "bout_a_billion_frames", [](const fs::path&) {
    return with(bout_frames({"--out", "fr"}), "--frames", "1000000000");
  }, 2, "", "--frames 1000000000 is more than an hour", "fr", false, 10});
  add({"unbounded", "bout_an_hour_and_a_frame", [](const fs::path&) {
    return with(bout_frames({"--out", "fr"}), "--frames", "108001");
  }, 2, "", "--frames", "fr", false, 10});
  add({"unbounded", "bout_raw_pixels_over_budget", [](const fs::path&) {
    return with(with(bout_frames({"--out", "fr"}), "--size", "8192x8192"), "--frames", "1000");
  }, 2, "", "GiB of raw pixels", "fr", false, 10});
  add({"unbounded", "innocent_few_frames", [](const fs::path&) { return bout_frames({"--out", "fr"}); },
       0, "", "", "fr/frame_00002.png"});

  // ---- wrap: integer options parsed strictly ------------------------------------------------------
  const auto wrap = [&](const std::string& name, std::vector<std::string> args, const std::string& re, const std::string& output = "fr") {
    add({"wrap", name, [args](const fs::path& d) {
      spit(d / "in.glb", slurp(g_human_glb));
      return args;
    }, 2, "", re, output, false, 10});
  };
  wrap("bout_seed_minus_one", bout_frames({"--out", "fr", "--seed", "-1"}), "ringside bout: error: .*--seed");
  wrap("bout_seed_two_to_the_64", bout_frames({"--out", "fr", "--seed", "18446744073709551616"}), "ringside bout: error: .*--seed");
  wrap("bout_size_with_junk", with(bout_frames({"--out", "fr"}), "--size", "640x360junk"), "ringside bout: error: --size");
  wrap("bout_frames_hex", with(bout_frames({"--out", "fr"}), "--frames", "0x10"), "ringside bout: error: .*--frames");
  wrap("bout_export_empty", bout_frames({"--out", "fr", "--export", ""}), "ringside bout: error: --export");
  wrap("bout_out_empty", bout_frames({"--out", ""}), "ringside bout: error: .*output folder is empty");
  wrap("plot_pps_hex", {"plot", "in.glb", "--pps", "0x20", "-o", "out.png"}, "ringside plot: error: .*--pps", "out.png");
  wrap("render_size_hex", {"render", mini, "--size", "0x100", "-o", "out.png"}, "ringside render: error: .*--size", "out.png");
  wrap("sim_seed_minus_one", sim({"--assets", mini, "--seed", "-1", "--json", "out.json"}), "ringside sim: error: .*--seed", "out.json");
  wrap("clean_plot_empty", {"clean", "in.glb", "-o", "out.glb", "--plot", ""}, "ringside clean: error: --plot", "out.glb");
  wrap("clean_output_empty", {"clean", "in.glb", "-o", ""}, "ringside clean: error: the output path is empty", "");
  wrap("simplify_output_empty", {"simplify", "in.glb", "-o", ""}, "ringside simplify: error: the output path is empty", "");
  wrap("segment_output_empty", {"segment", "in.glb", "--suggest", "-o", ""}, "ringside segment: error: the output path is empty", "");
  wrap("simplify_report_empty", {"simplify", "in.glb", "-o", "out.glb", "--report", ""}, "ringside simplify: error: --report", "out.glb");
  add({"wrap", "innocent_largest_seed", [](const fs::path&) {
    return bout_frames({"--out", "fr", "--seed", "18446744073709551615"});
  }, 0, "", "", "fr/frame_00002.png"});
  add({"wrap", "innocent_leading_zeros_are_decimal", [](const fs::path&) {
    return with(bout_frames({"--out", "fr"}), "--frames", "010");  // ten frames, not eight (octal)
  }, 0, "", "", "fr/frame_00009.png"});

  // ---- nan: numbers beyond float never reach an output -------------------------------------------
  add({"nan", "bvh_rotation_1e39_cm", [](const fs::path& d) {
    spit(d / "in.bvh", bvh_rotation("1e39"));
    return std::vector<std::string>{"ingest", "in.bvh", "-o", "out.glb", "--units", "cm"};
  }, 1, "in.bvh:38:", "does not fit a float", "out.glb"});
  add({"nan", "bvh_rotation_minus_1e39", [](const fs::path& d) {
    spit(d / "in.bvh", bvh_rotation("-1e39"));
    return std::vector<std::string>{"ingest", "in.bvh", "-o", "out.glb"};
  }, 1, "in.bvh:38:", "does not fit a float", "out.glb"});
  add({"nan", "bvh_rotation_4e38_existing_output", [](const fs::path& d) {
    spit(d / "in.bvh", bvh_rotation("4e38"));
    return std::vector<std::string>{"ingest", "in.bvh", "-o", "out.glb", "--units", "mm"};
  }, 1, "in.bvh:38:", "does not fit a float", "out.glb", true});
  add({"nan", "innocent_rotation_3e38", [](const fs::path& d) {
    spit(d / "in.bvh", bvh_rotation("3e38"));
    return std::vector<std::string>{"ingest", "in.bvh", "-o", "out.glb", "--units", "cm"};
  }, 0, "", "", "out.glb"});

  // ---- root: a read-only file is refused by its mode bits (root's access() says yes) -------------
  const auto read_only = [](const fs::path& d, const std::string& name) {
    spit(d / name, "a read-only file\n");
    fs::permissions(d / name, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  };
  add({"root", "clean_onto_a_0444_file", [read_only](const fs::path& d) {
    spit(d / "in.glb", slurp(g_take_glb));
    read_only(d, "out.glb");
    return std::vector<std::string>{"clean", "in.glb", "-o", "out.glb"};
  }, 3, "out.glb", "read-only", "out.glb", true});
  add({"root", "ingest_onto_a_0444_file", [read_only](const fs::path& d) {
    spit(d / "in.bvh", good_bvh());
    read_only(d, "out.glb");
    return std::vector<std::string>{"ingest", "in.bvh", "-o", "out.glb"};
  }, 3, "out.glb", "read-only", "out.glb", true});
  add({"root", "bout_export_onto_a_0444_file", [read_only](const fs::path& d) {
    read_only(d, "r.glb");
    return bout_frames({"--out", "fr", "--export", "r.glb"});
  }, 3, "r.glb", "read-only", "r.glb", true});
  add({"root", "bout_frame_onto_a_0444_file", [read_only](const fs::path& d) {
    fs::create_directories(d / "fr");
    read_only(d, "fr/frame_00001.png");
    return bout_frames({"--out", "fr"});
  }, 3, "fr/frame_00001.png", "read-only", "fr/frame_00001.png", true});
  add({"root", "innocent_onto_a_writable_file", [](const fs::path& d) {
    spit(d / "in.bvh", good_bvh());
    spit(d / "out.glb", "an old take\n");
    return std::vector<std::string>{"ingest", "in.bvh", "-o", "out.glb"};
  }, 0, "", "", "out.glb"});
}
