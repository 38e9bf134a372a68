// A seeded mutation fuzz test of the model parser and generator: the project's own models,
// mutated ten thousand times (characters deleted, inserted, replaced; lines doubled,
// dropped, swapped; files cut short; deep nesting spliced in). Every mutant is either
// generated or refused with file:line:col inside the file; nothing else escapes, nothing
// crashes or hangs. A sample goes through the mbsgen program too: exit 1, nothing written.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

#include "cpp_emitter.h"
#include "kinematics_derivation.h"
#include "model_parser.h"
#include "symbolic_model.h"

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  return text;
}

// One random edit of the model text.
std::string mutate(std::string text, std::mt19937& random) {
  static const std::string alphabet = "()*+-/^,=[]\"#\\ \t0123456789.eEaqxyzt_TdispoyrbdgnmcfkX\n";
  auto pick = [&](std::size_t n) {
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(random);
  };
  const std::size_t at = text.empty() ? 0 : pick(text.size());
  switch (pick(9)) {
    case 0:
      if (!text.empty()) text.erase(at, 1 + pick(4));
      break;
    case 1: text.insert(at, 1, alphabet[pick(alphabet.size())]); break;
    case 2:
      if (!text.empty()) text[at] = alphabet[pick(alphabet.size())];
      break;
    case 3: text.resize(at); break;
    case 4: {
      auto lines = lines_of(text);
      if (!lines.empty())
        lines.insert(lines.begin() + static_cast<long>(pick(lines.size())),
                     lines[pick(lines.size())]);
      text = joined(lines);
      break;
    }
    case 5: {
      auto lines = lines_of(text);
      if (!lines.empty()) lines.erase(lines.begin() + static_cast<long>(pick(lines.size())));
      text = joined(lines);
      break;
    }
    case 6: {
      auto lines = lines_of(text);
      if (lines.size() > 1) std::swap(lines[pick(lines.size())], lines[pick(lines.size())]);
      text = joined(lines);
      break;
    }
    case 7: text.insert(at, std::string(50 + pick(300), "((-"[pick(3)])); break;
    default: text.insert(at, std::string(1, static_cast<char>(pick(32)))); break;  // control byte
  }
  return text;
}

// A refusal must read "FILE:LINE:COL: error: ..." with LINE within the file (or 1 for an
// empty one) and COL >= 1.
void check_refusal(const mbsgen::ModelError& e, const std::string& text) {
  const std::string message = e.what();
  INFO(message);
  const std::regex located(R"(^fuzz\.mbs:(\d+):(\d+): error: .+)");
  std::smatch m;
  REQUIRE(std::regex_search(message, m, located));
  const long line = std::stol(m[1]), column = std::stol(m[2]);
  const long lines = std::max<long>(1, static_cast<long>(lines_of(text).size()));
  CHECK(line >= 1);
  CHECK(line <= lines + 1);
  CHECK(column >= 1);
}

}  // namespace

TEST_CASE("fuzz: mutated models are generated or refused with file:line:col, never worse") {
  std::vector<std::string> seeds;
  for (const auto& entry : fs::directory_iterator(std::string(BUMPWAVE_SOURCE_DIR) + "/models"))
    if (entry.path().extension() == ".mbs") seeds.push_back(slurp(entry.path()));
  std::sort(seeds.begin(), seeds.end());
  REQUIRE(seeds.size() >= 5);
  std::mt19937 random(20261215);
  int refused = 0, generated = 0;
  const int cases = 10000;
  for (int i = 0; i < cases; ++i) {
    std::string text = seeds[static_cast<std::size_t>(i) % seeds.size()];
    const int edits = 1 + static_cast<int>(random() % 3);
    for (int k = 0; k < edits; ++k) text = mutate(text, random);
    INFO("case " << i << ":\n" << text);
    try {
      const mbsgen::Model model = mbsgen::parse_model(text, "fuzz.mbs");
      // Accepted: the symbolic stage must accept it too (or refuse it with a location); the
      // large models are generated one time in ten, to keep the test near 30 s.
      if (text.size() < 3000 || i % 10 == 0) {
        const mbsgen::SymbolicModel symbolic(model);
        const auto files = mbsgen::emit_cpp(model, mbsgen::derive_model(symbolic));
        CHECK_FALSE(files.source.empty());
      }
      ++generated;
    } catch (const mbsgen::ModelError& e) {
      check_refusal(e, text);
      ++refused;
    }
  }
  CHECK(refused > cases / 2);  // the mutations mostly break the file
  CHECK(generated > 50);       // and some survive to generation
}

TEST_CASE("fuzz: the mbsgen program refuses mutants with exit 1 and writes nothing") {
  const fs::path work = fs::temp_directory_path() / ("bumpwave-fuzz-" + std::to_string(::getpid()));
  fs::create_directories(work);
  const std::string seed = slurp(std::string(BUMPWAVE_SOURCE_DIR) + "/models/fl6_planar.mbs");
  std::mt19937 random(7);
  int tried = 0;
  for (int i = 0; i < 400 && tried < 40; ++i) {
    const std::string text = mutate(mutate(seed, random), random);
    try {
      mbsgen::parse_model(text, "fuzz.mbs");
      continue;  // accepted: not a refusal case
    } catch (const mbsgen::ModelError&) {
    }
    ++tried;
    std::ofstream(work / "fuzz.mbs", std::ios::binary | std::ios::trunc) << text;
    const std::string command = "cd " + work.string() + " && " + MBSGEN_EXECUTABLE +
                                " fuzz.mbs --out out > stdout 2> stderr";
    const int status = std::system(command.c_str());
    INFO(text);
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 1);
    CHECK_THAT(slurp(work / "stderr"), Catch::StartsWith("fuzz.mbs:"));
    CHECK_FALSE(fs::exists(work / "out"));
  }
  CHECK(tried == 40);
  fs::remove_all(work);
}
