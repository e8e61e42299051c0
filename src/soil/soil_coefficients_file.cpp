#include "soil_coefficients_file.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace soil {

std::vector<std::string> applyCoefficientsText(const std::string &text, const std::string &source,
                                               Table2 &table) {
  std::vector<std::string> set;
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos)
      line.erase(hash);
    std::istringstream words(line);
    std::string key;
    if (!(words >> key))
      continue;
    const std::string where = source + ":" + std::to_string(lineNo) + ": ";
    Regression *row = nullptr;
    for (Regression *r : table.rows())
      if (r->key == key)
        row = r;
    if (!row)
      throw std::runtime_error(where + "unknown row '" + key +
                               "' (expected youngs_modulus, shear_strength, cohesion, adhesion, "
                               "soil_friction or metal_friction)");
    std::vector<double> values;
    std::string word;
    while (words >> word) {
      char *end = nullptr;
      const double v = std::strtod(word.c_str(), &end);
      if (end == word.c_str() || *end != '\0' || !std::isfinite(v))
        throw std::runtime_error(where + "'" + word + "' is not a number");
      values.push_back(v);
    }
    if (values.size() < 2 || values.size() > 4)
      throw std::runtime_error(where + "row '" + key +
                               "' needs 2 to 4 coefficients (a b [c [d]]), got " +
                               std::to_string(values.size()));
    values.resize(4, 0.0);
    row->a = values[0];
    row->b = values[1];
    row->c = values[2];
    row->d = values[3];
    row->rPercent = -1; // the fit quality of the user's own regression is not known here
    set.push_back(key);
  }
  return set;
}

std::vector<std::string> applyCoefficientsFile(const std::string &path, Table2 &table) {
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error("cannot read coefficient file '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  return applyCoefficientsText(text.str(), path, table);
}

} // namespace soil
