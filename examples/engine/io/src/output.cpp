#include "io/output.hpp"

#include "io/errors.hpp"

#include <system_error>

namespace rptdem::io {

output_layout::output_layout(const std::filesystem::path& dir)
    : root(dir),
      history_csv(dir / "history.csv"),
      summary_json(dir / "summary.json"),
      config_toml(dir / "config.toml"),
      vtk_dir(dir / "vtk"),
      plots_dir(dir / "plots"),
      checkpoint(dir / "restart.ckpt") {
  for (const auto& d : {root, vtk_dir, plots_dir}) {
    std::error_code ec;
    std::filesystem::create_directories(d, ec);
    if (ec || !std::filesystem::is_directory(d))
      throw io_error("rptdem: cannot create output directory '" + d.string() +
                     "': " + (ec ? ec.message() : std::string("not a directory")));
  }
}

}  // namespace rptdem::io
