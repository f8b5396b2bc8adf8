#pragma once
// Paths and names of the capsim run file (H5MD 1.1 style). This header is
// the contract between the solver, the renderer and the paper scripts;
// docs/file-format.md describes the same layout for h5py users.
namespace capsim::layout {

inline constexpr const char* kParticles = "/particles/capsule";
inline constexpr const char* kPosition = "/particles/capsule/position";         // [F, N, 3] m
inline constexpr const char* kVelocity = "/particles/capsule/velocity";         // [F, N, 3] m/s
inline constexpr const char* kSpecies = "/particles/capsule/species";           // [F, N] int8 Kind
inline constexpr const char* kDensity = "/particles/capsule/density";           // [F, N] kg/m^3
inline constexpr const char* kPressure = "/particles/capsule/pressure";         // [F, N] Pa
inline constexpr const char* kIntactBonds = "/particles/capsule/intact_bonds";  // [F, N] int32
inline constexpr const char* kActive = "/particles/capsule/active";             // [F, N] uint8
inline constexpr const char* kBonds = "/connectivity/capsule_bonds";            // [B, 2] int32
inline constexpr const char* kBondR0 = "/connectivity/bond_r0";                 // [B] m
inline constexpr const char* kBondBreakStep = "/connectivity/bond_break_step";  // [B] int64, -1 intact
inline constexpr const char* kBondBreakTime = "/connectivity/bond_break_time";  // [B] s, -1 intact
inline constexpr const char* kFluidExit = "/fluid_exit";                        // per particle, first release
inline constexpr const char* kFluidExitStep = "/fluid_exit/step";               // [N] int64, -1 never released
inline constexpr const char* kFluidExitTime = "/fluid_exit/time";               // [N] s, -1 never released
inline constexpr const char* kFluidExitOffset = "/fluid_exit/offset";           // [N, 3] m, from the shell centroid
inline constexpr const char* kObservables = "/observables";
inline constexpr const char* kParameters = "/parameters/capsim";

// Derived at the end of a run (and by `capsim analyze`); replaced as a whole.
inline constexpr const char* kAnalysis = "/analysis";
inline constexpr const char* kCracks = "/analysis/cracks";                     // [C] per crack datasets
inline constexpr const char* kBondCrackId = "/analysis/cracks/bond_crack_id";  // [B] int32, -1 none
inline constexpr const char* kReleaseAnalysis = "/analysis/release";

}  // namespace capsim::layout
