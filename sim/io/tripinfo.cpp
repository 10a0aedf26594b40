#include "sim/io/tripinfo.hpp"

#include <expat.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace inlane::sim {
namespace {

struct Parse {
  XML_Parser parser = nullptr;
  std::string name;
  std::vector<TripInfo> trips;
  std::string error;  // the first one; expat is stopped there
};

std::string where(const Parse& p) {
  return p.name + ":" + std::to_string(XML_GetCurrentLineNumber(p.parser));
}

void fail(Parse& p, const std::string& what) {
  if (p.error.empty()) p.error = where(p) + ": " + what;
  XML_StopParser(p.parser, XML_FALSE);
}

// Attribute `key` as a finite number into out (left as it is when absent).
bool number(Parse& p, const char* element, const char* key, const char* text, double& out) {
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(value)) {
    fail(p, std::string("<") + element + "> attribute '" + key + "': expected a finite number, got '" + text + "'");
    return false;
  }
  out = value;
  return true;
}

void on_tripinfo(Parse& p, const char** attributes) {
  TripInfo trip;
  const struct {
    const char* key;
    double TripInfo::*field;
  } numbers[] = {{"depart", &TripInfo::depart_s},           {"arrival", &TripInfo::arrival_s},
                 {"duration", &TripInfo::duration_s},       {"routeLength", &TripInfo::route_length_m},
                 {"timeLoss", &TripInfo::time_loss_s},      {"waitingTime", &TripInfo::waiting_time_s}};
  for (const char** a = attributes; a[0] != nullptr; a += 2) {
    if (std::strcmp(a[0], "id") == 0) trip.id = a[1];
    if (std::strcmp(a[0], "vType") == 0) trip.vtype = a[1];
    for (const auto& n : numbers)
      if (std::strcmp(a[0], n.key) == 0 && !number(p, "tripinfo", n.key, a[1], trip.*n.field)) return;
  }
  if (trip.id.empty()) return fail(p, "<tripinfo> without an id");
  p.trips.push_back(trip);
}

void on_emissions(Parse& p, const char** attributes) {
  if (p.trips.empty()) return fail(p, "<emissions> outside a <tripinfo>");
  TripInfo& trip = p.trips.back();
  trip.has_emissions = true;
  for (const char** a = attributes; a[0] != nullptr; a += 2) {
    if (std::strcmp(a[0], "fuel_abs") == 0 && !number(p, "emissions", "fuel_abs", a[1], trip.fuel_mg)) return;
    if (std::strcmp(a[0], "CO2_abs") == 0 && !number(p, "emissions", "CO2_abs", a[1], trip.co2_mg)) return;
  }
}

void XMLCALL start_element(void* data, const char* element, const char** attributes) {
  Parse& p = *static_cast<Parse*>(data);
  if (std::strcmp(element, "tripinfo") == 0) on_tripinfo(p, attributes);
  else if (std::strcmp(element, "emissions") == 0) on_emissions(p, attributes);
}

}  // namespace

std::vector<TripInfo> parse_tripinfo_text(const std::string& xml, const std::string& name) {
  std::unique_ptr<XML_ParserStruct, decltype(&XML_ParserFree)> parser(XML_ParserCreate(nullptr), &XML_ParserFree);
  if (!parser) throw std::runtime_error(name + ": cannot create an XML parser");
  Parse p;
  p.parser = parser.get();
  p.name = name;
  XML_SetUserData(p.parser, &p);
  XML_SetStartElementHandler(p.parser, start_element);
  const XML_Status status = XML_Parse(p.parser, xml.data(), static_cast<int>(xml.size()), XML_TRUE);
  if (!p.error.empty()) throw std::runtime_error(p.error);
  if (status != XML_STATUS_OK)
    throw std::runtime_error(where(p) + ": " + XML_ErrorString(XML_GetErrorCode(p.parser)) +
                             " (expected SUMO's tripinfo XML)");
  return p.trips;
}

std::vector<TripInfo> read_tripinfo(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open for reading");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_tripinfo_text(text.str(), path);
}

}  // namespace inlane::sim
