#include "sim/scene_values.h"

#include <fmt/format.h>
#include <mujoco/mjxmacro.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <string_view>
#include <type_traits>

#include "core/error.h"

namespace smart {
namespace {

// The MuJoCo object type of an array whose rows are counted by `rows` ("nbody"), if any.
mjtObj objectTypeOfRows(std::string_view rows) {
  struct Row {
    std::string_view count;
    mjtObj type;
  };
  static constexpr Row kRows[] = {
      {"nbody", mjOBJ_BODY},       {"njnt", mjOBJ_JOINT},     {"ngeom", mjOBJ_GEOM},
      {"nsite", mjOBJ_SITE},       {"ncam", mjOBJ_CAMERA},    {"nlight", mjOBJ_LIGHT},
      {"nmesh", mjOBJ_MESH},       {"nskin", mjOBJ_SKIN},     {"nhfield", mjOBJ_HFIELD},
      {"ntex", mjOBJ_TEXTURE},     {"nmat", mjOBJ_MATERIAL},  {"npair", mjOBJ_PAIR},
      {"nexclude", mjOBJ_EXCLUDE}, {"neq", mjOBJ_EQUALITY},   {"ntendon", mjOBJ_TENDON},
      {"nu", mjOBJ_ACTUATOR},      {"nsensor", mjOBJ_SENSOR}, {"nnumeric", mjOBJ_NUMERIC},
      {"ntext", mjOBJ_TEXT},       {"ntuple", mjOBJ_TUPLE},   {"nkey", mjOBJ_KEY},
  };
  for (const Row& r : kRows)
    if (r.count == rows) return r.type;
  return mjOBJ_UNKNOWN;
}

std::string objectLabel(const mjModel* m, mjtObj type, int id) {
  const char* name = mj_id2name(m, type, id);
  const std::string kind = type == mjOBJ_EQUALITY ? "equality" : mju_type2Str(type);
  if (name && *name) return fmt::format("{} '{}'", kind, name);
  // An unnamed element is found by the body it belongs to.
  const int* body_of = type == mjOBJ_GEOM     ? m->geom_bodyid
                       : type == mjOBJ_SITE   ? m->site_bodyid
                       : type == mjOBJ_CAMERA ? m->cam_bodyid
                       : type == mjOBJ_LIGHT  ? m->light_bodyid
                       : type == mjOBJ_JOINT  ? m->jnt_bodyid
                                              : nullptr;
  if (!body_of) return fmt::format("{} {}", kind, id);
  return fmt::format("{} {} of {}", kind, id, objectLabel(m, mjOBJ_BODY, body_of[id]));
}

// Where a number of an mjModel array is: its object ("body 'mug_2'") and its index there.
struct Place {
  std::string owner;
  int index;
};

// Element (row, col) of an array of `cols` columns whose rows are counted by `rows`.
Place placeOf(const mjModel* m, std::string_view rows, int row, int col, int cols) {
  // Packed arrays (data of all numerics, vertices of all meshes): the owner is the last object
  // whose address is at or before the row, the index counts from that address.
  auto packed = [&](mjtObj type, int count, const int* adr) -> Place {
    int owner = -1;
    for (int i = 0; i < count; ++i)
      if (adr[i] <= row && (owner < 0 || adr[i] >= adr[owner])) owner = i;
    if (owner < 0) return {fmt::format("element {}", row), col};
    return {objectLabel(m, type, owner), (row - adr[owner]) * cols + col};
  };
  if (rows == "nv") return {objectLabel(m, mjOBJ_JOINT, m->dof_jntid[row]), col};
  if (rows == "nq") return packed(mjOBJ_JOINT, m->njnt, m->jnt_qposadr);
  if (rows == "nnumericdata") return packed(mjOBJ_NUMERIC, m->nnumeric, m->numeric_adr);
  if (rows == "nmeshvert") return packed(mjOBJ_MESH, m->nmesh, m->mesh_vertadr);
  if (rows == "nhfielddata") return packed(mjOBJ_HFIELD, m->nhfield, m->hfield_adr);
  const mjtObj type = objectTypeOfRows(rows);
  if (type == mjOBJ_UNKNOWN) return {fmt::format("element {} of {}", row, rows.substr(1)), col};
  return {objectLabel(m, type, row), col};
}

// Arrays MuJoCo's compiler computes from others (inertia from geoms, reference poses): a number
// there that is not finite comes from an attribute, which is reported instead when it is one.
bool isDerived(std::string_view field) {
  static constexpr std::string_view kDerived[] = {
      "body_ipos",         "body_iquat",      "body_mass",        "body_subtreemass",
      "body_inertia",      "body_invweight0", "dof_invweight0",   "dof_M0",
      "geom_rbound",       "cam_poscom0",     "cam_pos0",         "cam_mat0",
      "light_poscom0",     "light_pos0",      "light_dir0",       "tendon_length0",
      "tendon_invweight0", "actuator_acc0",   "actuator_length0", "actuator_lengthrange"};
  for (std::string_view d : kDerived)
    if (d == field) return true;
  return false;
}

// The first number that is not finite, preferring one in an array the scene writes itself.
class NonFinite {
 public:
  void note(std::string_view field, Place place, double value) {
    const bool derived = isDerived(field);
    if (found_ && (!found_derived_ || derived)) return;
    found_ = true;
    found_derived_ = derived;
    message_ = fmt::format("{}: {}[{}] is {}", place.owner, field, place.index, value);
  }
  bool found() const { return found_; }
  bool foundAttribute() const { return found_ && !found_derived_; }
  const std::string& message() const { return message_; }

 private:
  bool found_ = false, found_derived_ = false;
  std::string message_;
};

// One array of mjModel, rows x cols; arrays of integers, bytes and characters are skipped.
template <typename T>
void noteNonFinite([[maybe_unused]] const mjModel* m, [[maybe_unused]] NonFinite& out,
                   [[maybe_unused]] const char* field, [[maybe_unused]] const T* values,
                   [[maybe_unused]] const char* rows_name, [[maybe_unused]] int rows,
                   [[maybe_unused]] int cols) {
  if constexpr (std::is_floating_point_v<T>) {
    if (out.foundAttribute()) return;
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) {
        const double v = values[static_cast<size_t>(r) * cols + c];
        if (!std::isfinite(v)) return out.note(field, placeOf(m, rows_name, r, c, cols), v);
      }
  }
}

template <typename T>
void noteNonFinite(NonFinite& out, const char* owner, const char* field, const T* values,
                   int count) {
  for (int i = 0; i < count; ++i)
    if (!std::isfinite(values[i])) return out.note(field, {owner, i}, values[i]);
}

}  // namespace

void requireFiniteScene(const mjModel* m, const std::filesystem::path& file) {
  MJMODEL_POINTERS_PREAMBLE(m)
  NonFinite bad;
#define X(type, name, nr, nc) noteNonFinite<type>(m, bad, #name, m->name, #nr, m->nr, nc);
  MJMODEL_POINTERS
#undef X
  const mjOption& o = m->opt;
  noteNonFinite(bad, "option", "timestep", &o.timestep, 1);
  noteNonFinite(bad, "option", "apirate", &o.apirate, 1);
  noteNonFinite(bad, "option", "impratio", &o.impratio, 1);
  noteNonFinite(bad, "option", "tolerance", &o.tolerance, 1);
  noteNonFinite(bad, "option", "gravity", o.gravity, 3);
  noteNonFinite(bad, "option", "wind", o.wind, 3);
  noteNonFinite(bad, "option", "magnetic", o.magnetic, 3);
  noteNonFinite(bad, "option", "density", &o.density, 1);
  noteNonFinite(bad, "option", "viscosity", &o.viscosity, 1);
  noteNonFinite(bad, "option", "o_margin", &o.o_margin, 1);
  noteNonFinite(bad, "option", "o_solref", o.o_solref, mjNREF);
  noteNonFinite(bad, "option", "o_solimp", o.o_solimp, mjNIMP);
  const mjVisual& v = m->vis;
  noteNonFinite(bad, "visual global", "fovy", &v.global.fovy, 1);
  noteNonFinite(bad, "visual global", "ipd", &v.global.ipd, 1);
  noteNonFinite(bad, "visual map", "znear", &v.map.znear, 1);
  noteNonFinite(bad, "visual map", "zfar", &v.map.zfar, 1);
  noteNonFinite(bad, "visual map", "fogstart", &v.map.fogstart, 1);
  noteNonFinite(bad, "visual map", "fogend", &v.map.fogend, 1);
  noteNonFinite(bad, "visual map", "haze", &v.map.haze, 1);
  noteNonFinite(bad, "visual map", "shadowclip", &v.map.shadowclip, 1);
  noteNonFinite(bad, "visual map", "shadowscale", &v.map.shadowscale, 1);
  noteNonFinite(bad, "visual headlight", "ambient", v.headlight.ambient, 3);
  noteNonFinite(bad, "visual headlight", "diffuse", v.headlight.diffuse, 3);
  noteNonFinite(bad, "visual headlight", "specular", v.headlight.specular, 3);
  const mjStatistic& s = m->stat;
  noteNonFinite(bad, "statistic", "extent", &s.extent, 1);
  noteNonFinite(bad, "statistic", "center", s.center, 3);
  noteNonFinite(bad, "statistic", "meaninertia", &s.meaninertia, 1);
  noteNonFinite(bad, "statistic", "meansize", &s.meansize, 1);
  noteNonFinite(bad, "statistic", "meanmass", &s.meanmass, 1);
  if (bad.found())
    throw SmartError(fmt::format("{}: {}, every number in a scene must be finite", file.string(),
                                 bad.message()));
}

}  // namespace smart
