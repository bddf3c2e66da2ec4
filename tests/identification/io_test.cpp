// The provenance of identified models has one home (identify_provenance): the files read
// from a folder and the same text held in memory (the Python module's identify() of a
// Reduction) give the provenance the committed pipeline models carry.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/csv_table.hpp"
#include "common/json.hpp"
#include "identification/io.hpp"

namespace sitfly::identification {
namespace {

namespace fs = std::filesystem;

const fs::path kDir = fs::path(SITFLY_SOURCE_DIR) / "identification" / "sitfly-2010";

Json committed_provenance() {
  return parse_json(read_text_file(kDir / "A.json"), "A.json").at("provenance");
}

TEST(IdentifyProvenance, FilesReadBesideTheOutputsGiveTheCommittedProvenance) {
  const IdentifyInputs in = read_identify_inputs(kDir / "coefficients.csv");
  EXPECT_EQ(identify_provenance(in, kDir, "reduction.json campaign block", {}),
            committed_provenance());
}

TEST(IdentifyProvenance, TextInMemoryGivesTheSameProvenanceAsTheFiles) {
  const IdentifyInputs in =
      identify_inputs_of_text(read_text_file(kDir / "coefficients.csv"),
                              read_text_file(kDir / "reduction.json"), "coefficients.csv");
  EXPECT_EQ(identify_provenance(in, "", "reduction.json campaign block", {}),
            committed_provenance());
  // Named relative to another output folder, as `sitfly identify DIR/coefficients.csv -o
  // OUT` names them.
  const IdentifyInputs files = read_identify_inputs(kDir / "coefficients.csv");
  const Json elsewhere =
      identify_provenance(files, kDir / "out", "reduction.json campaign block", {});
  EXPECT_EQ(elsewhere.at("inputs"), (Json{{"../coefficients.csv", in.coefficients_sha256},
                                          {"../reduction.json", in.reduction_sha256}}));
}

TEST(IdentifyProvenance, WithoutReductionJsonOnlyTheTableIsNamed) {
  const IdentifyInputs in = identify_inputs_of_text(read_text_file(kDir / "coefficients.csv"),
                                                    std::nullopt, "coefficients.csv");
  const Json p = identify_provenance(in, "", "defaulted", {});
  EXPECT_EQ(p.at("inputs").size(), 1U);
  EXPECT_FALSE(p.contains("reduction"));
  EXPECT_EQ(p.at("reference_source"), "defaulted");
}

}  // namespace
}  // namespace sitfly::identification
