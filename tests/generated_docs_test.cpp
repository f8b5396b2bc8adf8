// The generated references are committed as generated: docs/file-format.md from
// the format declarations (capsim file-format-doc). docs/config.md has its own
// check in config_errors_test.cpp; the ctest `generated_docs` runs both commands.
#include <gtest/gtest.h>

#include <fstream>

#include "io/file_format_doc.hpp"

using namespace capsim;

TEST(FileFormatDoc, CommittedDocumentIsUpToDate) {
  std::ifstream in(std::string(CAPSIM_SOURCE_DIR) + "/docs/file-format.md");
  ASSERT_TRUE(in) << "docs/file-format.md missing: run `capsim file-format-doc > docs/file-format.md`";
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(doc, file_format_markdown()) << "regenerate with `capsim file-format-doc > docs/file-format.md`";
}

TEST(FileFormatDoc, ListsEveryObservableAndSummaryKeyAndTheSpecies) {
  const std::string doc = file_format_markdown();
  for (const char* name : {"`plate_force_N`", "`final_displacement`", "`paper_particles`", "`analysis_error`",
                           "`release_resultant_length`", "0 fluid, 1 shell, 2 lower_plate, 3 upper_plate"})
    EXPECT_NE(doc.find(name), std::string::npos) << name;
  EXPECT_EQ(doc.find("{{"), std::string::npos);
}
