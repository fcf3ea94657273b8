#pragma once

// What the tests of the heat stage's ParaView frames share (HeatFramesTest, MpiRunTest): a
// frame's temperatures read back by id, and the check of a heated bed's series against its
// state.csv.

#include "../unit/io/TestFiles.hpp"
#include "tdem/io/Numbers.hpp"
#include "tdem/io/ParticleFile.hpp"
#include "tdem/io/Vtk.hpp"

#include <cstdint>
#include <filesystem>
#include <gtest/gtest.h>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace tdem::test {

/// The values of the DataArray `name` of the .vtp text `text`, in its order (read by hand: no
/// std::regex on a long text).
inline std::vector<double> vtpArray(const std::string& text, const std::string& name) {
    const std::size_t at = text.find("Name=\"" + name + "\"");
    const std::size_t begin = text.find('>', at);
    const std::size_t end = text.find("</DataArray>", begin);
    std::vector<double> values;
    if (at == std::string::npos || begin == std::string::npos || end == std::string::npos) {
        ADD_FAILURE() << "no DataArray " << name;
        return values;
    }
    std::istringstream numbers(text.substr(begin + 1, end - begin - 1));
    for (std::string word; numbers >> word;) {
        values.push_back(parseDouble(word).value_or(-1.0));
    }
    return values;
}

/// The temperature of each id in the frame `file`: a .vtp, or a .pvtp with its pieces joined.
inline std::map<std::uint32_t, double> frameTemperatures(const std::filesystem::path& file) {
    std::vector<std::filesystem::path> pieces{file};
    if (file.extension() == ".pvtp") {
        pieces.clear();
        const std::string index = readText(file);
        const std::string key = "<Piece Source=\"";
        for (std::size_t at = index.find(key); at != std::string::npos;
             at = index.find(key, at + 1)) {
            const std::size_t from = at + key.size();
            pieces.push_back(file.parent_path() / index.substr(from, index.find('"', from) - from));
        }
    }
    std::map<std::uint32_t, double> temperature;
    for (const std::filesystem::path& piece : pieces) {
        const std::string text = readText(piece);
        const std::vector<double> id = vtpArray(text, "id");
        const std::vector<double> t = vtpArray(text, "temperature");
        EXPECT_EQ(id.size(), t.size()) << piece;
        for (std::size_t k = 0; k < id.size() && k < t.size(); ++k) {
            temperature[static_cast<std::uint32_t>(id[k])] = t[k];
        }
    }
    return temperature;
}

/// Expects the ParaView series of the bed heated in `dir` (frames.pvd): frames at `times`, every
/// sphere at `initial` [K] in the first, and the last holding each sphere's state.csv
/// temperature (the end of the heating), bit for bit.
inline void expectHeatFrames(const std::filesystem::path& dir, const std::vector<double>& times,
                             double initial) {
    SCOPED_TRACE(dir.string());
    const std::vector<VtkFrame> frames =
        pvdFrames(readText(dir / "frames.pvd"), (dir / "frames.pvd").string());
    ASSERT_EQ(frames.size(), times.size());
    for (std::size_t k = 0; k < frames.size(); ++k) {
        EXPECT_EQ(frames[k].time, times[k]) << "frame " << k;
    }
    const Particles state = readParticleFile(dir / "state.csv").particles;
    const std::map<std::uint32_t, double> first = frameTemperatures(dir / frames.front().file);
    const std::map<std::uint32_t, double> last = frameTemperatures(dir / frames.back().file);
    ASSERT_EQ(first.size(), state.localCount());
    ASSERT_EQ(last.size(), state.localCount());
    for (const auto& [id, t] : first) {
        ASSERT_EQ(t, initial) << "id " << id << " at t = 0";
    }
    for (std::size_t i = 0; i < state.localCount(); ++i) {
        ASSERT_EQ(last.at(state.id[i]), state.temperature[i]) << "id " << state.id[i];
    }
}

} // namespace tdem::test
