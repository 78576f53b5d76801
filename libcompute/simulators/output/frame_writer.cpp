// frame_writer.cpp — formats by name and the series writer of make_writer (frame_writer.hpp).
#include "libcompute/simulators/output/frame_writer.hpp"

#include <algorithm>
#include <cctype>
#include <system_error>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/output/atomic_file.hpp"

namespace viper::output {

namespace {

constexpr Format kFormats[] = {Format::Vtp, Format::LammpsDump, Format::ExtendedXyz, Format::Csv};

std::string lower(std::string_view text) {
    std::string out(text);
    for (char& c : out) {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return out;
}

std::string safe_file_name(std::string_view name) {
    std::string out;
    for (const char c : name) {
        const bool ok =
            std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
        out += ok ? c : '_';
    }
    if (out.empty() || out == "." || out == "..") {
        out = "frame";
    }
    return out;
}

class SeriesWriter final : public FrameWriter {
  public:
    SeriesWriter(Format format, std::filesystem::path directory, std::string scene,
                 WriterOptions options)
        : format_(format),
          directory_(std::move(directory)),
          scene_(std::move(scene)),
          options_(std::move(options)),
          lock_(directory_),
          removed_leftovers_(remove_abandoned_temporaries(directory_)) {
        if (format_ == Format::Vtp) {
            pvd_ = read_pvd(pvd_path());
        }
    }

    Format format() const override { return format_; }

    std::filesystem::path frame_path(std::uint64_t step) const override {
        std::string digits = std::to_string(step);
        if (digits.size() < 8) {
            digits.insert(0, 8 - digits.size(), '0');
        }
        return directory_ / (scene_ + "_" + digits + std::string(extension(format_)));
    }

    std::filesystem::path write(const DataSet& data_set, const FrameInfo& frame) override {
        const ObjectGroup& spheres = data_set.group(options_.group);
        std::filesystem::path path = frame_path(frame.step);
        switch (format_) {
            case Format::Vtp: {
                write_vtp(path, spheres, frame, options_.binary);
                const std::string file = path.filename().string();
                std::erase_if(pvd_, [&file](const PvdEntry& e) { return e.file == file; });
                pvd_.push_back({frame.time, file});
                std::stable_sort(
                    pvd_.begin(), pvd_.end(),
                    [](const PvdEntry& a, const PvdEntry& b) { return a.time < b.time; });
                write_pvd(pvd_path(), pvd_);
                break;
            }
            case Format::LammpsDump:
                write_lammps_dump(path, data_set, spheres, frame);
                break;
            case Format::ExtendedXyz: {
                const auto species = options_.species.find(data_set.name());
                write_extended_xyz(path, data_set, spheres, frame,
                                   species == options_.species.end() ? std::vector<std::string>{}
                                                                     : species->second);
                break;
            }
            case Format::Csv:
                write_csv(path, spheres);
                break;
        }
        return path;
    }

    const std::filesystem::path& directory() const override { return directory_; }
    std::filesystem::path series_path() const override {
        return format_ == Format::Vtp ? pvd_path() : std::filesystem::path{};
    }
    const std::vector<std::filesystem::path>& removed_leftovers() const override {
        return removed_leftovers_;
    }
    const std::string& lock_unavailable() const override { return lock_.unavailable(); }

  private:
    std::filesystem::path pvd_path() const { return directory_ / (scene_ + ".pvd"); }

    Format format_;
    std::filesystem::path directory_;
    std::string scene_;
    WriterOptions options_;
    DirectoryLock lock_;  // before anything reads or writes the folder
    std::vector<std::filesystem::path> removed_leftovers_;
    std::vector<PvdEntry> pvd_;
};

}  // namespace

std::string_view to_string(Format format) {
    switch (format) {
        case Format::Vtp:
            return "vtp";
        case Format::LammpsDump:
            return "lammps";
        case Format::ExtendedXyz:
            return "xyz";
        case Format::Csv:
            return "csv";
    }
    return "invalid Format";
}

std::string_view extension(Format format) {
    switch (format) {
        case Format::Vtp:
            return ".vtp";
        case Format::LammpsDump:
            return ".dump";
        case Format::ExtendedXyz:
            return ".xyz";
        case Format::Csv:
            return ".csv";
    }
    return "";
}

Format format_from_string(std::string_view name) {
    const std::string key = lower(name);
    if (key == "vtk") {
        return Format::Vtp;
    }
    if (key == "dump") {
        return Format::LammpsDump;
    }
    if (key == "extxyz") {
        return Format::ExtendedXyz;
    }
    for (const Format format : kFormats) {
        if (key == to_string(format)) {
            return format;
        }
    }
    throw Error("unknown output format '" + std::string(name) +
                "' (valid: vtp, lammps, xyz, csv; also vtk, dump, extxyz)");
}

std::unique_ptr<FrameWriter> make_writer(Format format, const std::filesystem::path& directory,
                                         std::string_view scene_name,
                                         const WriterOptions& options) {
    std::error_code error;
    std::filesystem::create_directories(directory, error);
    if (error) {
        throw Error("cannot create output directory '" + directory.string() +
                    "': " + error.message());
    }
    if (!std::filesystem::is_directory(directory)) {
        throw Error("output directory '" + directory.string() + "' is not a directory");
    }
    return std::make_unique<SeriesWriter>(format, directory, safe_file_name(scene_name), options);
}

}  // namespace viper::output
