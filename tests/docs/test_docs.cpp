// softmotion — the guides show the programs the tests compile, verbatim.
//
// Every `<!-- snippet: PATH -->` marker in a guide must be followed by a fenced
// code block whose text is exactly the file PATH (relative to the repository), so
// that a reader copies code that builds and runs (tests/docs/CMakeLists.txt runs
// each snippet). Every snippet file must be shown somewhere.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace {

std::string read(const std::string& relative) {
  std::ifstream f(std::string(SOFTMOTION_SOURCE_DIR) + "/" + relative, std::ios::binary);
  if (!f) return {};
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// Checks every marker of `guide`; returns the snippet paths it shows.
std::set<std::string> check_guide(const std::string& guide) {
  const std::string text = read(guide);
  EXPECT_FALSE(text.empty()) << guide << " not found";
  std::set<std::string> shown;
  const std::string marker = "<!-- snippet: ";
  for (std::size_t at = text.find(marker); at != std::string::npos; at = text.find(marker, at + 1)) {
    const std::size_t name_end = text.find(" -->", at);
    if (name_end == std::string::npos) {
      ADD_FAILURE() << guide << ": unterminated snippet marker";
      break;
    }
    const std::string path = text.substr(at + marker.size(), name_end - at - marker.size());
    const std::size_t open = text.find("```", name_end);
    const std::size_t body = text.find('\n', open);
    const std::size_t close = text.find("\n```", body);
    if (close == std::string::npos) {  // (ASSERT_* cannot return a value)
      ADD_FAILURE() << guide << ": no code block after the marker of " << path;
      break;
    }
    const std::string block = text.substr(body + 1, close + 1 - (body + 1));
    const std::string file = read(path);
    EXPECT_FALSE(file.empty()) << path << " (shown in " << guide << ") not found";
    EXPECT_EQ(block, file) << guide << " shows a different text than " << path;
    shown.insert(path);
  }
  return shown;
}

TEST(DocsTest, GuidesShowTheCompiledSnippetsVerbatim) {
  const std::set<std::string> shown = check_guide("docs/getting_started.md");
  for (const char* snippet : {"docs/snippets/first_motion.cpp", "docs/snippets/six_axes.cpp",
                              "docs/snippets/pose_motion.cpp", "docs/snippets/control_loop_1khz.cpp"}) {
    EXPECT_EQ(shown.count(snippet), 1u) << snippet << " is not shown in docs/getting_started.md";
  }
}

TEST(DocsTest, TheGuideShowsThePackageConsumer) {
  const std::string guide = read("docs/getting_started.md");
  const std::string consumer = read("tests/package/consumer/CMakeLists.txt");
  ASSERT_FALSE(consumer.empty());
  EXPECT_NE(guide.find(consumer), std::string::npos) << "docs/getting_started.md lost the consumer CMakeLists.txt";
}

}  // namespace
