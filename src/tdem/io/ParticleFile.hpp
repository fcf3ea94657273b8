#pragma once

// Beds in and out as text (docs/case-file.md, "Particle files"), so beds from LIGGGHTS, LAMMPS,
// Yade or a spreadsheet can enter tdem, and tdem's beds can leave it. Every number is written with
// 17 significant digits, so a bed read back is bit-identical (its contacts survive).
//
// CSV: a header line naming the columns, any order, comma-separated; `x,y,z,radius` required;
// optional `id`, `vx,vy,vz` (all three), `wx,wy,wz` (all three), `temperature`, `material` (a
// sphere-material index or name, see readParticleFile). Lines starting with
// '#' and blank lines are skipped, as is a UTF-8 byte-order mark. Any other column is an error
// naming it.
//
// LIGGGHTS/LAMMPS text dump (`dump custom`): the LAST snapshot in the file is read (the end state
// of a run is what one imports). `ITEM: ATOMS` must name x y z (or xu yu zu) and radius (or
// diameter); id, vx vy vz, omegax omegay omegaz (or wx wy wz) and temperature (or f_Temp,
// f_Temp[0]) are used when present, and `type` with the case's particles.types (the material of
// each atom type); other columns (type without particles.types, fx, mass, ...) are ignored and
// listed in ParticleFileContents::ignored_columns. Scaled coordinates (xs) are refused.
//
// Yade text (`yade.export.text`, `ymport.text`): a first line `#format x_y_z_r`, then one sphere
// per line as blank-separated `x y z r`; other '#' lines are comments.
//
// LAMMPS/LIGGGHTS data file (`read_data`, atom styles sphere and granular): see LammpsData.hpp.
//
// The format is detected from the content: a file whose first non-blank line starts with "ITEM:"
// is a dump, with the word "#format" a Yade text file; a file with a header line `<N> atoms` after
// its title and before its first section a data file; anything else CSV (a CSV header that names
// no CSV columns gets an error naming the other formats and what each starts with). Particles
// keep the file's row order; each gets material 0 unless a CSV file's `material` column or, with
// particles.types, a dump's or data file's atom type says.

#include "tdem/core/Particles.hpp"
#include "tdem/core/Vec3.hpp"

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace tdem {

enum class ParticleFileFormat { Csv, LammpsDump, YadeText, LammpsData };

/// An axis-aligned box [m].
struct Box {
    Vec3 lo;
    Vec3 hi;
};

/// A bed read from a file, with what the file did and did not say.
struct ParticleFileContents {
    /// The spheres: id, position, radius and, where the file has them, velocity, angular
    /// velocity and temperature (else 0). Derived fields are not set: call setDerived().
    Particles particles;
    ParticleFileFormat format = ParticleFileFormat::Csv;
    bool has_id = false;               ///< ids came from the file (else 0, 1, 2, ... by row)
    bool has_velocity = false;         ///< vx vy vz were given
    bool has_angular_velocity = false; ///< wx wy wz (omegax ...) were given
    bool has_temperature = false;      ///< temperature was given
    bool has_material = false; ///< a CSV `material` column, or types mapped by particles.types
    std::optional<long long> timestep;        ///< dump: the snapshot's ITEM: TIMESTEP
    std::optional<Box> box;                   ///< dump: ITEM: BOX BOUNDS; data file: xlo xhi ...
    std::vector<std::string> ignored_columns; ///< dump or data file columns tdem does not use
};

/// Reads a CSV file, LIGGGHTS/LAMMPS text dump or data file, or Yade text file. Throws tdem::Error
/// naming the file, line, column and what is wrong: missing or unknown columns, a wrong number of
/// fields, text that is not a number, NaN/inf, a radius <= 0, a temperature < 0 (0 K means not
/// set), duplicate ids, a declared atom count that does not match the rows, a truncated file, no
/// particles at all, two spheres overlapping by more than the run's health check allows (25% of the
/// smaller radius, HealthLimits::max_relative_overlap; e.g. one sphere listed twice), or a bed
/// whose extent overflows a double, or a `material` that is neither an index below
/// `material_names.size()` nor one of the names (the case's sphereMaterialNames(); empty: any
/// index up to 65535, no names).
///
/// `type_materials` (the case's particles.types as indices, typeMaterials()) gives the material of
/// LAMMPS atom type t at [t - 1]: a dump's `type` column and a data file's atom-type then set each
/// sphere's material, and a type outside 1 to type_materials.size(), a dump without a `type`
/// column, or a CSV or Yade file (no types) is an error. Empty: types are ignored (material 0).
ParticleFileContents readParticleFile(const std::filesystem::path& file,
                                      std::span<const std::string> material_names = {},
                                      std::span<const std::uint16_t> type_materials = {});

/// As readParticleFile, from text; `source_name` names it in errors.
ParticleFileContents parseParticleText(std::string_view text, const std::string& source_name,
                                       std::span<const std::string> material_names = {},
                                       std::span<const std::uint16_t> type_materials = {});

/// Part `part` of `parts` of a CSV particle file (particlesToCsv's form: a run's state.csv): its
/// particle rows k with k % parts == part, the file read one line at a time, so that a bed split
/// over the ranks is read without one rank holding the whole file or bed. The rows kept get
/// readParticleFile's checks, and the checks among rows (duplicate ids, overlaps) are made among
/// them; a row not kept is not parsed. Materials are indices. Throws as readParticleFile, and
/// for a file with no particle rows; an empty part is none.
ParticleFileContents readParticleCsvRows(const std::filesystem::path& file, std::size_t part,
                                         std::size_t parts);

/// The material of LAMMPS atom type `type` under `type_materials` (readParticleFile); sets `why`
/// (and returns 0) for a type that has none.
std::uint16_t materialOfType(long long type, std::span<const std::uint16_t> type_materials,
                             std::string& why);

/// The checks every reader makes on a bed once all its rows are in: its extent fits a double, and
/// no two spheres overlap by more than the run's health check allows. `lines[i]` is the line of
/// particle i in `source_name`, for the error.
void checkParticleBed(const Particles& particles, const std::vector<int>& lines,
                      const std::string& source_name);

/// The format parseParticleText reads `text` as (see the detection rule above).
ParticleFileFormat detectParticleFileFormat(std::string_view text);

/// The local particles as CSV: `id,x,y,z,radius,vx,vy,vz,wx,wy,wz,temperature`, 17 digits, and a
/// `material` column (the index) when any particle's material is not 0.
std::string particlesToCsv(const Particles& particles);

/// The local particles as one LAMMPS `dump custom` snapshot with columns
/// `id type x y z vx vy vz omegax omegay omegaz radius temperature` (type = material + 1) and
/// the given box (default: the spheres' bounding box), 17 digits.
std::string particlesToDump(const Particles& particles, long long timestep = 0,
                            const std::optional<Box>& box = std::nullopt);

/// Writes particlesToCsv / particlesToDump atomically (see AtomicFile.hpp).
void writeParticlesCsv(const std::filesystem::path& file, const Particles& particles);
void writeParticlesDump(const std::filesystem::path& file, const Particles& particles,
                        long long timestep = 0, const std::optional<Box>& box = std::nullopt);

} // namespace tdem
