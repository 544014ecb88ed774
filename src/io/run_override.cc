#include "handy/io/run_override.h"

#include "batch_common.h"

namespace handy::io {

std::vector<std::string> OverrideTexts(const std::vector<RunOverride>& overrides) {
  std::vector<std::string> out;
  out.reserve(overrides.size());
  for (const RunOverride& o : overrides) out.push_back(o.text);
  return out;
}

std::vector<std::string> ReproducingTexts(const std::vector<RunOverride>& overrides) {
  std::vector<std::string> out;
  for (const RunOverride& o : overrides)
    if (!o.SetsName()) out.push_back(o.text);
  return out;
}

std::optional<size_t> OverrideOf(const std::vector<RunOverride>& overrides,
                                 const std::string& error_key) {
  for (size_t k = overrides.size(); k-- > 0;) {  // the last one applied wins
    if (detail::KeyUnder(error_key, detail::OverrideKey(overrides[k].text))) return k;
  }
  return std::nullopt;
}

}  // namespace handy::io
