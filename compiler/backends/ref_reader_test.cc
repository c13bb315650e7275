#include "compiler/backends/ref_reader.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "compiler/backends/backend.h"

namespace weldc {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Reads `text` as a job file and writes it again with the ref back-end.
std::string round_trip(const std::string& text, std::string* errors) {
  SourceManager sources;
  const int source = sources.add("job.job", text);
  Diagnostics diags;
  const auto job = read_ref_job(sources, source, diags);
  *errors = render_text(diags, sources);
  if (!job) return "";
  job::Job j;
  j.section = "S";
  j.file_stem = "S";
  j.program = &job->program;
  j.points = job->points;
  const auto files = backend_named("ref")->emit(j, diags, {});
  return files ? (*files)[0].contents : "";
}

TEST(RefReader, EveryGoldenJobReadsBackToTheSameText) {
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(WELDC_SOURCE_DIR "/tests/golden/compile")) {
    if (e.path().extension() != ".job") continue;
    const std::string text = read(e.path());
    std::string errors;
    EXPECT_EQ(round_trip(text, &errors), text) << e.path() << "\n" << errors;
    ++files;
  }
  EXPECT_GE(files, 4);
}

TEST(RefReader, ReadsTheConditionsAndPoints) {
  SourceManager sources;
  const int source = sources.add("job.job",
                                 "001 WSET MAIN=12 SENSOR=1\n002 ARCON\n003 WEAVE P02 POS WD0 AD0 WVF12\n004 ARCOF END=2\n"
                                 ";\nT00 = 0.0000 -0.5034 1.0837 0.0000 -1.6799 0.0000\n;\n");
  Diagnostics diags;
  const auto job = read_ref_job(sources, source, diags);
  ASSERT_TRUE(job) << render_text(diags, sources);
  ASSERT_EQ(job->program.conditions.size(), 1u);
  EXPECT_EQ(job->program.conditions[0].name, "c12");
  EXPECT_EQ(job->program.conditions[0].number, 12);
  EXPECT_TRUE(job->program.conditions[0].weave_width_mm.has_value());
  ASSERT_EQ(job->points.size(), 1u);
  EXPECT_EQ(job->points[0].name, "T00");
  EXPECT_DOUBLE_EQ(job->points[0].joints[1], -0.5034);
}

TEST(RefReader, ReportsWhatItCannotReadWithItsPlace) {
  std::string errors;
  round_trip("001 HOME V=20.0% HF=1\n003 GETP P01\n002 MOVL T01 V=fast PL=0 D0\n004 JUMP *A\n;\nT00 = 1 2 3\n;\n",
             &errors);
  EXPECT_EQ(errors,
            "job.job:2:1: error: expected the line number 002 [E0800]\n"
            "2 | 003 GETP P01\n"
            "  | ^^^\n"
            "job.job:3:1: error: expected the line number 004 [E0800]\n"
            "3 | 002 MOVL T01 V=fast PL=0 D0\n"
            "  | ^^^\n"
            "job.job:3:10: error: 'T01' is not among the job's teaching points [E0800]\n"
            "3 | 002 MOVL T01 V=fast PL=0 D0\n"
            "  |          ^^^\n"
            "job.job:3:14: error: expected a speed above 0 [E0800]\n"
            "3 | 002 MOVL T01 V=fast PL=0 D0\n"
            "  |              ^^^^^^\n"
            "job.job:4:1: error: expected the line number 003 [E0800]\n"
            "4 | 004 JUMP *A\n"
            "  | ^^^\n"
            "job.job:4:5: error: 'JUMP' is not an instruction of the reference format [E0800]\n"
            "4 | 004 JUMP *A\n"
            "  |     ^^^^\n"
            "job.job:6:1: error: expected a teaching point: Tnn = j1 j2 j3 j4 j5 j6 (radians) [E0800]\n"
            "6 | T00 = 1 2 3\n"
            "  | ^^^\n"
            "7 errors\n");
}

}  // namespace
}  // namespace weldc
