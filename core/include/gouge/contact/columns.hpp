// The contact columns every law provides, by name, meaning and unit; the
// pointers a law's loop works on; and the history a contact forgets when it
// opens. The columns other engines read (docs/plugin-guide.md, "What reads
// the contact columns"):
//   real, sliding    the contact state (layer measurements, healing)
//   nx, ny, fn, fs_* the contact force (measurements, the servo)
//   kn, ks           the TANGENT stiffnesses dFn/dδ and dFs/dus at the
//                    current state: the servo's wall stiffness and the
//                    critical timestep read them (stiffness_view.hpp). A
//                    linear law's are its springs, fixed when the contact
//                    forms; a nonlinear law updates them every step. A law
//                    whose kn is one constant for every contact declares
//                    both values once instead (Scene::uniform_stiffness,
//                    Columns::kStiffnessUniform) and has no such columns.
//   slip             the plastic slip this step (healing's reset rule)
// The elastic energy is not computed from these columns: every law
// publishes its own (energy.hpp).
#pragma once

#include <cstdint>
#include <vector>

#include "gouge/reduce.hpp"
#include "gouge/scene.hpp"
#include "gouge/thread_team.hpp"

namespace gouge::contact {

struct Columns {
  ColumnId<std::int8_t> real, sliding;  // one byte each (Table's Int8)
  ColumnId<double> nx, ny, fn, fsx, fsy, kn, ks, slip;  // history and state
  ColumnId<double> fx, fy, t1, t2;                      // scratch, per step (kForceColumns)

  // Whether the per-step forces are table columns (a law one contact at a
  // time: lifecycle.hpp, ForceReduction::apply) or the law's own row records
  // (cundall_strack: ForceReduction::apply_rows).
  static constexpr bool kForceColumns = true, kNoForceColumns = false;
  // Whether kn and ks are columns, or one pair of values the law declares in
  // Scene::uniform_stiffness (then kn and ks stay invalid ids).
  static constexpr bool kStiffnessColumns = true, kStiffnessUniform = false;

  void add(Table& C, bool force_columns = kForceColumns, bool stiffness_columns = kStiffnessColumns) {
    auto i8 = [&](const char* n, const char* doc) { return C.add<std::int8_t>({n, ColumnType::Int8, "", doc, true}); };
    auto real_col = [&](const char* n, const char* unit, const char* doc, bool ckpt = true) {
      return C.add<double>({n, ColumnType::Real, unit, doc, ckpt});
    };
    real = i8("real", "1 while the pair is in contact (overlap >= 0), 0 otherwise");
    sliding = i8("sliding", "1 if the contact slid this step (see the law for the criterion)");
    nx = real_col("nx", "", "contact normal x, from particle 1 to 2");
    ny = real_col("ny", "", "contact normal y");
    fn = real_col("fn", "N",
                  "normal force (repulsive > 0; slightly negative only with viscous damping as a contact opens)");
    fsx = real_col("fs_x", "N", "shear force on particle 2, x (YADE's shearForce)");
    fsy = real_col("fs_y", "N", "shear force on particle 2, y");
    if (stiffness_columns) {
      kn = real_col("kn", "N/m", "normal tangent stiffness dFn/dδ (a linear law's: fixed when the contact formed)");
      ks = real_col("ks", "N/m", "shear tangent stiffness dFs/dus (a linear law's: fixed when the contact formed)");
    }
    slip = real_col("slip", "m", "plastic slip this step");
    if (!force_columns) return;
    fx = real_col("f_x", "N", "contact force on particle 1, x (scratch)", false);
    fy = real_col("f_y", "N", "contact force on particle 1, y (scratch)", false);
    t1 = real_col("torque1", "N m", "torque on particle 1 (scratch)", false);
    t2 = real_col("torque2", "N m", "torque on particle 2 (scratch)", false);
  }
};

// Raw pointers to the pair and the common columns, fetched once per step
// (fx, fy, t1, t2 null without the force columns; kn, ks null without the
// stiffness columns).
struct ColumnPointers {
  const std::int32_t *id1, *id2, *shx, *shy;
  std::int8_t *real, *sliding;
  double *nx, *ny, *fn, *fsx, *fsy, *kn, *ks, *slip, *fx, *fy, *t1, *t2;
  ColumnPointers(Scene& s, const Columns& c)
      : id1(s.contacts.col(s.c.id1).data()),
        id2(s.contacts.col(s.c.id2).data()),
        shx(s.contacts.col(s.c.shift_x).data()),
        shy(s.contacts.col(s.c.shift_y).data()),
        real(s.contacts.col(c.real).data()),
        sliding(s.contacts.col(c.sliding).data()),
        nx(s.contacts.col(c.nx).data()),
        ny(s.contacts.col(c.ny).data()),
        fn(s.contacts.col(c.fn).data()),
        fsx(s.contacts.col(c.fsx).data()),
        fsy(s.contacts.col(c.fsy).data()),
        kn(c.kn.valid() ? s.contacts.col(c.kn).data() : nullptr),
        ks(c.ks.valid() ? s.contacts.col(c.ks).data() : nullptr),
        slip(s.contacts.col(c.slip).data()),
        fx(c.fx.valid() ? s.contacts.col(c.fx).data() : nullptr),
        fy(c.fy.valid() ? s.contacts.col(c.fy).data() : nullptr),
        t1(c.t1.valid() ? s.contacts.col(c.t1).data() : nullptr),
        t2(c.t2.valid() ? s.contacts.col(c.t2).data() : nullptr) {}
};

// Marks a pair whose contact opened this step; erase_opened() then resets it.
inline constexpr std::int8_t kOpened = -1;

// Columns reset when a contact opens: everything but the pair and its image,
// and the per-step scratch. Call in setup(), after every plugin added its own.
inline std::vector<std::size_t> history_columns(const Table& C) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < C.column_count(); ++i) {
    const ColumnSpec& cs = C.spec(i);
    const bool core = cs.name == "id1" || cs.name == "id2" || cs.name == "shift_x" || cs.name == "shift_y";
    if (!core && cs.checkpointed) out.push_back(i);
  }
  return out;
}

// Resets every history column of the pairs marked kOpened (a contact that
// opened forgets everything, plugin history included): erase_opened_rows on
// rows [lo, hi) (cundall_strack calls it per batch, in its own loop), or
// erase_opened on the whole table. Rows are independent: in parallel
// (serial, it would cap two threads' speed-up at 1e4 disks).
inline void erase_opened_rows(Table& C, std::int8_t* real, const std::vector<std::size_t>& history, std::size_t lo,
                              std::size_t hi) {
  for (std::size_t k = lo; k < hi; ++k) {
    if (real[k] != kOpened) continue;
    for (std::size_t col : history) C.reset_cell(col, k);
    real[k] = 0;
  }
}
inline void erase_opened(Table& C, std::int8_t* real, const std::vector<std::size_t>& history) {
  const std::size_t m = C.size();
  parallel_ranges(m, worth_threads(m), [&](std::size_t lo, std::size_t hi) { erase_opened_rows(C, real, history, lo, hi); });
}

}  // namespace gouge::contact
