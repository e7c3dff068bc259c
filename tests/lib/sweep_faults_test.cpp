// Sweeps under faults: determinism (1 and 2 jobs, repeated runs), a sweep
// killed with SIGKILL and resumed gives the tables of an uninterrupted one,
// point records are sealed (a truncated or damaged one is rerun), a record
// from another binary is rerun unless reuse_stale (and then provenance.json
// says so), and a sweep with a failed point exits 1 saying how many.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "lib/harness/sweep.hpp"

extern char** environ;

namespace sphconv {
namespace {

namespace fs = std::filesystem;

// Burgers, u0 = 1/2 + sin 2πx, periodic, against Lax–Oleinik, theory regime.
std::string burgers_study(double t_end, const std::string& h, double eps0) {
  return "dimension = 1\nt_end = " + std::to_string(t_end) + R"(
[domain]
shape = "interval"
lo = [0.0]
hi = [1.0]
periodic = true
[model]
flux = "burgers"
[initial]
kind = "sine"
offset = 0.5
[discretization]
h = 0.01
eps = 0.05
cfl = 0.5
[exact]
kind = "lax-oleinik"
[sweep]
regime = "theory"
h = )" + h + "\neps0 = " + std::to_string(eps0) + "\nalpha = 0.4\n";
}

// Past the shock: five points of ~0.4 to 1.4 s (the kill test needs time
// between the first record and the end).
const std::string kStudy = burgers_study(1.0, "[0.004, 0.003, 0.002, 0.0015, 0.001]", 0.04);
// Small points (milliseconds) for the in-process tests.
const std::string kSmall = burgers_study(0.3, "[0.02, 0.01, 0.005, 0.0025]", 0.08);

fs::path fresh_dir(const std::string& name) {
  const auto d = fs::temp_directory_path() / ("sphconv_sweep_faults_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string read(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// errors.csv without the timing columns (wall_seconds, cpu_seconds): the
// columns a rerun must reproduce bit for bit (10 significant digits).
std::string untimed_csv(const fs::path& f) {
  std::istringstream in(read(f));
  std::string line, out;
  std::vector<int> drop;
  for (int row = 0; std::getline(in, line); ++row) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream ls(line);
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    if (row == 0)
      for (int i = 0; i < static_cast<int>(cells.size()); ++i)
        if (cells[i].size() > 8 && cells[i].compare(cells[i].size() - 8, 8, "_seconds") == 0) drop.push_back(i);  // every timing
    for (int i = 0; i < static_cast<int>(cells.size()); ++i)
      if (std::find(drop.begin(), drop.end(), i) == drop.end()) out += cells[i] + ",";
    out += "\n";
  }
  return out;
}

// Runs `sphconv args...` as a child; returns its pid.
pid_t spawn(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  const std::string bin = SPHCONV_BINARY;
  argv.push_back(const_cast<char*>(bin.c_str()));
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, bin.c_str(), &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

int wait_exit_code(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The numbers of a sweep that must not depend on scheduling or repetition.
void expect_same_numbers(const SweepOutcome& a, const SweepOutcome& b) {
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    ASSERT_TRUE(a.points[i].result && b.points[i].result) << i;
    const RunResult &x = *a.points[i].result, &y = *b.points[i].result;
    EXPECT_EQ(x.steps, y.steps) << i;
    EXPECT_EQ(x.tau_min, y.tau_min) << i;
    EXPECT_EQ(x.mass_final, y.mass_final) << i;
    EXPECT_EQ(x.errors->l1, y.errors->l1) << i;
    EXPECT_EQ(x.errors->l2, y.errors->l2) << i;
    EXPECT_EQ(x.errors->linf, y.errors->linf) << i;
    EXPECT_EQ(x.max_principle_violation, y.max_principle_violation) << i;
  }
  for (std::size_t r = 0; r < a.rates.size(); ++r) EXPECT_EQ(a.rates[r].slope, b.rates[r].slope);
}

TEST(SweepFaults, OneAndTwoJobsAndRepeatedRunsAreBitwiseEqual) {
  const Study s = parse_study(toml::parse(kSmall), "<small>");
  SweepOptions one, two;
  two.jobs = 2;
  const SweepOutcome a = run_sweep(s, one), b = run_sweep(s, two), c = run_sweep(s, one);
  EXPECT_EQ(b.jobs, 2);
  expect_same_numbers(a, b);
  expect_same_numbers(a, c);
}

TEST(SweepFaults, KilledSweepResumesToTheTablesOfAnUninterruptedOne) {
  const fs::path dir = fresh_dir("kill");
  const fs::path study = dir / "study.toml", killed = dir / "killed", whole = dir / "whole";
  std::ofstream(study) << kStudy;
  const pid_t pid = spawn({"sweep", study.string(), "--out", killed.string()});
  // The largest point (the finest, point 4) runs first (lib/harness/sweep.cpp).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(killed / "points" / "point-4.toml") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ASSERT_TRUE(fs::exists(killed / "points" / "point-4.toml"));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  // Killed mid-way: points left to run and no tables (else the test proves nothing).
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  ASSERT_FALSE(fs::exists(killed / "errors.csv"));
  ASSERT_FALSE(fs::exists(killed / "points" / "point-0.toml"));
  const auto first_record = read(killed / "points" / "point-4.toml");
  EXPECT_EQ(wait_exit_code(spawn({"sweep", study.string(), "--out", killed.string()})), 0);
  EXPECT_EQ(read(killed / "points" / "point-4.toml"), first_record);  // reused, not rerun
  EXPECT_EQ(wait_exit_code(spawn({"sweep", study.string(), "--out", whole.string()})), 0);
  EXPECT_EQ(untimed_csv(killed / "errors.csv"), untimed_csv(whole / "errors.csv"));
  EXPECT_EQ(read(killed / "rates.csv"), read(whole / "rates.csv"));
  EXPECT_EQ(read(killed / "fits.csv"), read(whole / "fits.csv"));
  fs::remove_all(dir);
}

TEST(SweepFaults, SealedRecordsRoundTripAndRefuseDamage) {
  const std::string body = "fingerprint = \"x\"\nL1 = 0.25\n";
  const std::string sealed = sealed_record(body);
  ASSERT_TRUE(unseal_record(sealed));
  EXPECT_EQ(*unseal_record(sealed), body);
  EXPECT_FALSE(unseal_record(body));                                       // no seal
  EXPECT_FALSE(unseal_record(sealed.substr(0, sealed.size() - 1)));        // seal cut
  EXPECT_FALSE(unseal_record(sealed.substr(body.size() - 5)));             // head cut
  std::string flipped = sealed;
  flipped[flipped.find("0.25") + 3] = '6';
  EXPECT_FALSE(unseal_record(flipped));                                    // a digit changed
  EXPECT_FALSE(unseal_record(sealed + "L2 = 1\n"));                        // a line after the seal
}

TEST(SweepFaults, TruncatedOrDamagedRecordIsRerun) {
  const fs::path dir = fresh_dir("seal");
  const Study s = parse_study(toml::parse(kSmall), "<small>");
  SweepOptions opt;
  opt.out_dir = dir.string();
  const SweepOutcome first = run_sweep(s, opt);
  const fs::path r1 = dir / "points" / "point-1.toml", r2 = dir / "points" / "point-2.toml";
  // Truncated at a line boundary after the fingerprint: valid TOML with the
  // right fingerprint and the errors, only later keys (steps, τ) lost, no seal.
  std::string text = read(r1);
  const std::string truncated = text.substr(0, text.find("\nsteps = ") + 1);
  ASSERT_EQ(toml::parse(truncated)["fingerprint"].value_or(std::string()), sweep_points(s)[1].fingerprint);
  std::ofstream(r1, std::ios::trunc) << truncated;
  // Damaged in place: one digit of the error changed, seal kept.
  text = read(r2);
  const std::size_t at = text.find("L1 = ") + 8;
  text[at] = text[at] == '1' ? '2' : '1';
  std::ofstream(r2, std::ios::trunc) << text;
  const SweepOutcome again = run_sweep(s, opt);
  EXPECT_TRUE(again.points[0].reused);
  EXPECT_FALSE(again.points[1].reused);
  EXPECT_FALSE(again.points[2].reused);
  EXPECT_TRUE(again.points[3].reused);
  expect_same_numbers(first, again);
  EXPECT_TRUE(unseal_record(read(r1)));  // rewritten whole
  fs::remove_all(dir);
}

TEST(SweepFaults, RecordFromAnotherBinaryIsRerunUnlessReuseStale) {
  const fs::path dir = fresh_dir("stale");
  const Study s = parse_study(toml::parse(kSmall), "<small>");
  SweepOptions opt;
  opt.out_dir = dir.string();
  opt.binary = "build A";
  run_sweep(s, opt);
  opt.binary = "build B";
  const SweepOutcome b = run_sweep(s, opt);
  for (const auto& p : b.points) EXPECT_FALSE(p.reused);  // another binary's numbers: rerun
  const auto record = unseal_record(read(dir / "points" / "point-0.toml"));
  ASSERT_TRUE(record);
  EXPECT_EQ(toml::parse(*record)["binary"].value_or(std::string()), "build B");
  EXPECT_TRUE(run_sweep(s, opt).points[0].reused);  // same binary: reused
  // Under --collect a stale record is missing, and the message says why.
  SweepOptions collect = opt;
  collect.binary = "build C";
  collect.collect_only = true;
  try {
    run_sweep(s, collect);
    FAIL() << "stale records collected";
  } catch (const MissingPoints& e) {
    EXPECT_NE(std::string(e.what()).find("4 of them written by another binary"), std::string::npos) << e.what();
  }
  // --reuse-stale: reused, marked, and listed in provenance.json with B.
  opt.binary = "build C";
  opt.reuse_stale = true;
  const SweepOutcome c = run_sweep(s, opt);
  for (const auto& p : c.points) {
    EXPECT_TRUE(p.reused && p.stale);
    EXPECT_EQ(p.binary, "build B");
  }
  write_sweep_outputs(s, c, dir.string());
  const std::string prov = read(dir / "provenance.json");
  EXPECT_NE(prov.find("\"reuse_stale\": true"), std::string::npos) << prov;
  EXPECT_NE(prov.find("\"stale_points_reused\": 4"), std::string::npos) << prov;
  EXPECT_NE(prov.find("\"binary\": \"build B\""), std::string::npos) << prov;
  EXPECT_NE(prov.find("\"binary\": \"build C\""), std::string::npos) << prov;
  fs::remove_all(dir);
}

TEST(SweepFaults, SweepWithAFailedPointExitsOneAndSaysHowMany) {
  const fs::path dir = fresh_dir("failed");
  const fs::path study = dir / "study.toml", out = dir / "out";
  std::ofstream(study) << kSmall;
  // A directory where point 1's particle file must go: renaming onto it fails, so that point
  // fails (an error, not an instability) and the others run.
  fs::create_directories(out / "points" / "point-1.particles.csv");
  const fs::path err = dir / "stderr.txt";
  const std::string cmd = std::string(SPHCONV_BINARY) + " sweep " + study.string() + " --out " + out.string() +
                          " > /dev/null 2> " + err.string();
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_NE(read(err).find("1 of 4 point(s) failed"), std::string::npos) << read(err);
  EXPECT_NE(read(out / "errors.csv").find(",failed,"), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "points" / "point-1.toml"));  // not recorded: a rerun retries it
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sphconv
