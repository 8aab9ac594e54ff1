#include "rotorbeam/io/provenance.h"

#include <array>
#include <cstdint>
#include <nettle/sha2.h>

namespace rotorbeam {

const char* ProgramVersion() { return ROTORBEAM_VERSION; }

std::string Sha256Hex(std::string_view bytes) {
  sha256_ctx ctx;
  sha256_init(&ctx);
  sha256_update(&ctx, bytes.size(), reinterpret_cast<const std::uint8_t*>(bytes.data()));
  std::array<std::uint8_t, SHA256_DIGEST_SIZE> digest{};
  sha256_digest(&ctx, digest.size(), digest.data());
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(2 * digest.size());
  for (std::size_t i = 0; i < digest.size(); ++i) {
    out += kHex[digest[i] >> 4];
    out += kHex[digest[i] & 0xf];
  }
  return out;
}

nlohmann::json ProvenanceJson(const std::vector<CaseInput>& inputs) {
  nlohmann::json files = nlohmann::json::array();
  for (const CaseInput& in : inputs) files.push_back({{"file", in.file}, {"sha256", in.sha256}});
  return {{"program", "rotorbeam"}, {"version", ProgramVersion()}, {"inputs", files}};
}

nlohmann::json WithProvenance(nlohmann::json result, const std::vector<CaseInput>& inputs) {
  result["provenance"] = ProvenanceJson(inputs);
  return result;
}

}  // namespace rotorbeam
