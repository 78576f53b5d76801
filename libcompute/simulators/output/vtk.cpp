// vtk.cpp — VTK XML PolyData (.vtp) frames and .pvd collections (see frame_writer.hpp).
//
// File layout (VTK XML format version 1.0, 64-bit block headers):
//   <VTKFile type="PolyData" version="1.0" byte_order="LittleEndian" header_type="UInt64">
//     <PolyData><FieldData> TimeValue, Step </FieldData>
//       <Piece NumberOfPoints="n" NumberOfVerts="n" …>
//         <PointData Scalars="radius"> one DataArray per attribute </PointData>
//         <Points> Float64 centres </Points>
//         <Verts> connectivity 0…n−1, offsets 1…n (so ParaView draws every point) </Verts>
//   then either inline ASCII arrays or <AppendedData encoding="raw">_ followed, per array, by
//   a UInt64 byte count and the raw bytes; each DataArray's offset points at its count.
#include <bit>
#include <cstring>
#include <fstream>
#include <sstream>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/output/atomic_file.hpp"
#include "libcompute/simulators/output/detail/frame_data.hpp"
#include "libcompute/simulators/output/frame_writer.hpp"

namespace viper::output {

namespace {

using detail::append_number;
using detail::Double3;

std::string_view vtk_type(ElementType component) {
    switch (component) {
        case ElementType::Int:
            return "Int32";
        case ElementType::UInt:
            return "UInt32";
        default:
            return "Float32";
    }
}

std::string xml_escape(std::string_view text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            case '\'':
                out += "&apos;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

std::string xml_unescape(std::string_view text) {
    static constexpr std::pair<std::string_view, char> kEntities[] = {
        {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
    std::string out;
    for (std::size_t i = 0; i < text.size();) {
        bool replaced = false;
        if (text[i] == '&') {
            for (const auto& [entity, c] : kEntities) {
                if (text.substr(i, entity.size()) == entity) {
                    out += c;
                    i += entity.size();
                    replaced = true;
                    break;
                }
            }
        }
        if (!replaced) {
            out += text[i++];
        }
    }
    return out;
}

// Collects the arrays of one file: their XML headers in place, their bytes in the appended
// block (binary) or inline (ASCII).
class VtpBuilder {
  public:
    explicit VtpBuilder(bool binary) : binary_(binary) {}

    // `count` tuples of `components` values; `append_text(out, i, c)` writes one value as text,
    // `append_bytes(out, i)` one tuple's raw bytes.
    template <class TextFn, class BytesFn>
    void array(std::string& xml, std::string_view indent, std::string_view type,
               std::string_view name, std::size_t components, std::size_t count,
               TextFn&& append_text, BytesFn&& append_bytes) {
        xml += indent;
        xml += "<DataArray type=\"";
        xml += type;
        xml += "\" Name=\"" + xml_escape(name) + "\"";
        if (components != 1) {
            xml += " NumberOfComponents=\"" + std::to_string(components) + "\"";
        }
        if (binary_) {
            xml += " format=\"appended\" offset=\"" + std::to_string(appended_.size()) + "\"/>\n";
            const std::size_t size_at = appended_.size();
            appended_.resize(size_at + sizeof(std::uint64_t));
            for (std::size_t i = 0; i < count; ++i) {
                append_bytes(appended_, i);
            }
            const std::uint64_t bytes = appended_.size() - size_at - sizeof(std::uint64_t);
            std::memcpy(appended_.data() + size_at, &bytes, sizeof bytes);
            return;
        }
        xml += " format=\"ascii\">\n";
        for (std::size_t i = 0; i < count; ++i) {
            xml += indent;
            xml += "  ";
            for (std::size_t c = 0; c < components; ++c) {
                if (c > 0) {
                    xml += ' ';
                }
                append_text(xml, i, c);
            }
            xml += '\n';
        }
        xml += indent;
        xml += "</DataArray>\n";
    }

    bool binary() const { return binary_; }
    const std::string& appended() const { return appended_; }

  private:
    bool binary_;
    std::string appended_;
};

template <class T>
void append_raw(std::string& out, const T& value) {
    out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

}  // namespace

void write_vtp(const std::filesystem::path& path, const ObjectGroup& spheres,
               const FrameInfo& frame, bool binary) {
    const std::vector<Double3> centre = detail::centres(spheres);
    const std::size_t n = centre.size();
    const auto attributes = detail::data_attributes(spheres);
    VtpBuilder builder(binary);
    std::string xml;
    xml += "<?xml version=\"1.0\"?>\n";
    xml += "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"";
    xml += std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";
    xml += "\" header_type=\"UInt64\">\n";
    xml += "  <PolyData>\n";
    xml += "    <FieldData>\n";
    xml +=
        "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
        "format=\"ascii\">";
    append_number(xml, frame.time);
    xml += "</DataArray>\n";
    xml +=
        "      <DataArray type=\"UInt64\" Name=\"Step\" NumberOfTuples=\"1\" "
        "format=\"ascii\">";
    append_number(xml, frame.step);
    xml += "</DataArray>\n";
    xml += "    </FieldData>\n";
    const std::string count = std::to_string(n);
    xml += "    <Piece NumberOfPoints=\"" + count + "\" NumberOfVerts=\"" + count +
           "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
    xml += spheres.has_attribute("radius") ? "      <PointData Scalars=\"radius\">\n"
                                           : "      <PointData>\n";
    for (const Attribute* attribute : attributes) {
        const std::size_t components = component_count(attribute->type());
        builder.array(
            xml, "        ", vtk_type(component_type(attribute->type())), attribute->name(),
            components, n,
            [attribute](std::string& out, std::size_t i, std::size_t c) {
                detail::append_component(out, *attribute, i, c);
            },
            [attribute, components](std::string& out, std::size_t i) {
                // 4-byte components; Float3 padding is left out.
                out.append(
                    reinterpret_cast<const char*>(attribute->bytes() + i * attribute->stride()),
                    components * 4);
            });
    }
    xml += "      </PointData>\n";
    xml += "      <Points>\n";
    builder.array(
        xml, "        ", "Float64", "Points", 3, n,
        [&centre](std::string& out, std::size_t i, std::size_t c) {
            append_number(out, centre[i][c]);
        },
        [&centre](std::string& out, std::size_t i) {
            for (const double v : centre[i]) {
                append_raw(out, v);
            }
        });
    xml += "      </Points>\n";
    xml += "      <Verts>\n";
    builder.array(
        xml, "        ", "Int64", "connectivity", 1, n,
        [](std::string& out, std::size_t i, std::size_t) {
            append_number(out, static_cast<std::int64_t>(i));
        },
        [](std::string& out, std::size_t i) { append_raw(out, static_cast<std::int64_t>(i)); });
    builder.array(
        xml, "        ", "Int64", "offsets", 1, n,
        [](std::string& out, std::size_t i, std::size_t) {
            append_number(out, static_cast<std::int64_t>(i + 1));
        },
        [](std::string& out, std::size_t i) { append_raw(out, static_cast<std::int64_t>(i + 1)); });
    xml += "      </Verts>\n";
    xml += "    </Piece>\n";
    xml += "  </PolyData>\n";
    if (builder.binary()) {
        xml += "  <AppendedData encoding=\"raw\">\n   _";
        xml += builder.appended();
        xml += "\n  </AppendedData>\n";
    }
    xml += "</VTKFile>\n";
    write_file_atomically(path, xml);
}

void write_pvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries) {
    std::string xml;
    xml += "<?xml version=\"1.0\"?>\n";
    xml += "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"";
    xml += std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";
    xml += "\">\n  <Collection>\n";
    for (const PvdEntry& entry : entries) {
        xml += "    <DataSet timestep=\"";
        append_number(xml, entry.time);
        xml += "\" group=\"\" part=\"0\" file=\"" + xml_escape(entry.file) + "\"/>\n";
    }
    xml += "  </Collection>\n</VTKFile>\n";
    write_file_atomically(path, xml);
}

std::vector<PvdEntry> read_pvd(const std::filesystem::path& path) {
    std::vector<PvdEntry> entries;
    std::ifstream file(path, std::ios::binary);
    if (!file) {
        return entries;
    }
    std::ostringstream content;
    content << file.rdbuf();
    const std::string text = content.str();
    const auto attribute = [](std::string_view element, std::string_view name) {
        std::string key = " ";  // (not " " + std::string: GCC 12 -Wrestrict false positive)
        key += name;
        key += "=\"";
        const auto begin = element.find(key);
        if (begin == std::string_view::npos) {
            return std::string();
        }
        const auto value = begin + key.size();
        const auto end = element.find('"', value);
        return xml_unescape(element.substr(value, end - value));
    };
    for (std::size_t at = text.find("<DataSet "); at != std::string::npos;
         at = text.find("<DataSet ", at + 1)) {
        const auto end = text.find('>', at);
        if (end == std::string::npos) {
            break;
        }
        const std::string_view element(text.data() + at, end - at);
        PvdEntry entry;
        entry.file = attribute(element, "file");
        const std::string time = attribute(element, "timestep");
        if (entry.file.empty()) {
            continue;
        }
        std::from_chars(time.data(), time.data() + time.size(), entry.time);
        entries.push_back(std::move(entry));
    }
    return entries;
}

}  // namespace viper::output
