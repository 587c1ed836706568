// `osvp instance`: the visibility stage from the command line (mesh -> raw set-covering instance).
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "app/command_context.hpp"
#include "app/common_options.hpp"
#include "instances/base/error.hpp"
#include "instances/base/number_format.hpp"
#include "instances/formats/instance_io.hpp"
#include "instances/visibility/instance_builder.hpp"
#include "instances/voxels/surface_voxels.hpp"

namespace osvp {
namespace {

// The paper keeps a voxel as a coverage row only if more than 20 views see it.
constexpr std::int32_t kPaperRowFilter = 20;

VisibilityMethod method_flag(const std::string& name) {
  if (const std::optional<VisibilityMethod> m = value_of(kVisibilityMethodNames, name)) return *m;
  throw InputError("--visibility '" + name + "' is not a method (" +
                   joined_names(kVisibilityMethodNames) + ")");
}

std::int32_t unseen_rows(const Instance& instance) {
  std::int32_t n = 0;
  for (RowIndex i : index_range<RowIndex>(instance.num_rows()))
    n += instance.matrix.row_size(i) == 0 ? 1 : 0;
  return n;
}

void print_summary(const BuiltInstance& built, const InstanceBuildOptions& options,
                   std::ostream& out) {
  const Instance& in = built.instance;
  out << "mesh       " << options.mesh << " (" << built.mesh.mesh.vertices.size() << " vertices, "
      << built.mesh.mesh.triangles.size() << " triangles, scale "
      << format_fixed(built.mesh.scale, 6) << ")\n";
  out << "voxels     " << in.num_rows() << " (grid " << options.grid << ", resolution "
      << format_double(built.voxels.resolution) << ")\n";
  out << "views      " << in.num_columns() << " (" << built.views.source << ", radius "
      << format_double(options.view_radius) << ", min separation "
      << format_fixed(min_angular_separation_degrees(built.views.directions), 3) << " deg)\n";
  out << "nonzeros   " << in.matrix.num_nonzeros() << "\n";
  out << "seen > " << kPaperRowFilter << "  " << rows_seen_by_more_than(in, kPaperRowFilter)
      << " voxels (the paper's row filter)\n";
  out << "unseen     " << unseen_rows(in) << " voxels (demand 0)\n";
  double total = 0;
  for (const auto& t : built.times) {
    out << "time       " << format_fixed(t.seconds, 3) << " s  " << t.stage << "\n";
    total += t.seconds;
  }
  out << "time       " << format_fixed(total, 3) << " s  total\n";
}

}  // namespace

void add_instance_command(CLI::App& app, CommandContext& context) {
  struct Args {
    InstanceBuildOptions build;
    std::string out, octomap, method = "fast";
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "instance", "build the raw set-covering instance of a mesh (voxels x views visibility)");
  cmd->add_option("mesh", args->build.mesh,
                  "mesh file (PLY, OBJ, STL, OFF, glTF, ...) or builtin:NAME (sphere, box, cup, "
                  "torus, default)")
      ->required();
  cmd->add_option("-o,--out", args->out, "output instance (.osvp, .txt, .mps, .lp, .mtx)")
      ->required();
  cmd->add_option("--views", args->build.views,
                  "N: solve the hemisphere Tammes problem for N views; or a file of unit vectors")
      ->capture_default_str();
  cmd->add_option("--grid", args->build.grid, "voxels across [-1, 1] (resolution 2 / grid)")
      ->capture_default_str();
  cmd->add_option("--visibility", args->method,
                  "fast (dense grid, threads) or reference (OctoMap castRay)")
      ->capture_default_str();
  cmd->add_option("--view-radius", args->build.view_radius,
                  "camera distance from the centre, object units")
      ->capture_default_str();
  cmd->add_option("--object-radius", args->build.object_radius_m,
                  "real object radius in metres (recorded for metric outputs)")
      ->capture_default_str();
  cmd->add_option("--max-range", args->build.visibility.max_range, "ray length, object units")
      ->capture_default_str();
  cmd->add_option("--threads", args->build.visibility.threads,
                  "threads of the fast method (0 = all cores)")
      ->capture_default_str();
  cmd->add_option("--octomap", args->octomap,
                  "also write the voxels as an OctoMap .bt file (octovis)");
  cmd->callback([args, &context] {
    context.run = [args, &context] {
      refuse_output_naming_input(args->out, {args->build.mesh, args->build.views});
      refuse_output_naming_input(args->octomap, {args->build.mesh, args->build.views, args->out});
      args->build.method = method_flag(args->method);
      if (args->build.visibility.threads < 0 || args->build.visibility.threads > kMaxThreads)
        throw InputError("--threads must be in [0, " + std::to_string(kMaxThreads) + "], got " +
                         std::to_string(args->build.visibility.threads));
      args->build.visibility.interrupt = &context.interrupted;
      const BuiltInstance built = build_visibility_instance(args->build);
      throw_if_interrupted(context);
      if (!args->octomap.empty()) write_octomap_binary(built.voxels, args->octomap);
      write_instance(built.instance, args->out);
      print_summary(built, args->build, std::cout);
      std::cout << "wrote      " << args->out
                << (args->octomap.empty() ? "" : " and " + args->octomap) << "\n";
    };
  });
}

}  // namespace osvp
