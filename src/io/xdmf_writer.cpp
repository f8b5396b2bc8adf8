#include "io/xdmf_writer.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "io/durable_file.hpp"
#include "io/run_file_layout.hpp"

namespace capsim {
namespace {

// A hyperslab selecting frame f of a [F, N(, 3)] dataset.
void slab(std::ostream& out, const std::string& h5, const char* dataset, std::size_t frame, std::size_t frames,
          std::size_t n, int components, const char* number_type, int precision) {
  const std::string dims = std::to_string(n) + (components > 1 ? " " + std::to_string(components) : "");
  const std::string full = std::to_string(frames) + " " + dims;
  out << "        <DataItem ItemType=\"HyperSlab\" Dimensions=\"" << dims << "\">\n"
      << "          <DataItem Dimensions=\"3 " << (components > 1 ? 3 : 2) << "\" Format=\"XML\">" << frame
      << (components > 1 ? " 0 0 1 1 1 1 " : " 0 1 1 1 ") << dims << "</DataItem>\n"
      << "          <DataItem Dimensions=\"" << full << "\" NumberType=\"" << number_type << "\" Precision=\""
      << precision << "\" Format=\"HDF\">" << h5 << ":" << dataset << "/value</DataItem>\n"
      << "        </DataItem>\n";
}

}  // namespace

void write_xdmf(const std::string& path, const std::string& h5_name, std::size_t n,
                const std::vector<double>& frame_times) {
  std::ostringstream out;
  {
    const std::size_t frames = frame_times.size();
    out << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n"
        << "<Grid Name=\"capsule\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    struct Field {
      const char* name;
      const char* dataset;
      const char* type;
      int precision;
    };
    const Field fields[] = {{"species", layout::kSpecies, "Char", 1},
                            {"density", layout::kDensity, "Float", 8},
                            {"pressure", layout::kPressure, "Float", 8},
                            {"intact_bonds", layout::kIntactBonds, "Int", 4},
                            {"active", layout::kActive, "UChar", 1}};
    for (std::size_t f = 0; f < frames; ++f) {
      char time[64];
      std::snprintf(time, sizeof time, "%.9g", frame_times[f]);
      out << "  <Grid Name=\"frame" << f << "\" GridType=\"Uniform\">\n    <Time Value=\"" << time << "\"/>\n"
          << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\"/>\n"
          << "    <Geometry GeometryType=\"XYZ\">\n";
      slab(out, h5_name, layout::kPosition, f, frames, n, 3, "Float", 8);
      out << "    </Geometry>\n    <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">\n";
      slab(out, h5_name, layout::kVelocity, f, frames, n, 3, "Float", 8);
      out << "    </Attribute>\n";
      for (const Field& fd : fields) {
        out << "    <Attribute Name=\"" << fd.name << "\" AttributeType=\"Scalar\" Center=\"Node\">\n";
        slab(out, h5_name, fd.dataset, f, frames, n, 1, fd.type, fd.precision);
        out << "    </Attribute>\n";
      }
      out << "  </Grid>\n";
    }
    out << "</Grid>\n</Domain>\n</Xdmf>\n";
  }
  write_file_durably(path, out.str());
}

}  // namespace capsim
