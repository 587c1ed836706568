#include "paper/paper_tables.hpp"

#include <cmath>
#include <functional>
#include <map>
#include <sstream>

#include "analysis/statistics/descriptive.hpp"
#include "instances/base/number_format.hpp"

namespace osvp::paper {
namespace {

using Getter = std::function<double(const Run&)>;

// Per object, the value of `get` over the runs that match (averaged over variants such as seeds),
// in object order; objects missing a run are skipped consistently by the caller.
std::map<std::string, double> per_object(const std::vector<Run>& runs,
                                         const std::string& experiment, int alpha,
                                         const Getter& get, const std::string& variant = "*") {
  std::map<std::string, std::vector<double>> values;
  for (const Run& r : runs)
    if (r.experiment == experiment && r.alpha == alpha && (variant == "*" || r.variant == variant))
      values[r.object].push_back(get(r));
  std::map<std::string, double> out;
  for (const auto& [object, v] : values) out[object] = mean_of(v);
  return out;
}

std::vector<double> values_of(const std::map<std::string, double>& m) {
  std::vector<double> v;
  for (const auto& [k, x] : m) v.push_back(x);
  return v;
}

// Paired samples over the objects present in both.
std::pair<std::vector<double>, std::vector<double>> paired(const std::map<std::string, double>& a,
                                                           const std::map<std::string, double>& b) {
  std::vector<double> x, y;
  for (const auto& [k, v] : a)
    if (auto it = b.find(k); it != b.end()) {
      x.push_back(v);
      y.push_back(it->second);
    }
  return {x, y};
}

std::string mean_sd(const std::vector<double>& v, int decimals) {
  if (v.empty()) return "-";
  return format_fixed(mean_of(v), decimals) + " ± " +
         format_fixed(standard_deviation_of(v), decimals);
}

std::string p_value(const std::pair<std::vector<double>, std::vector<double>>& pairs) {
  const PairedTTest t = paired_t_test(pairs.first, pairs.second);
  if (t.pairs < 2) return "-";
  const std::string p = t.p_two_sided < 0.001 ? "<0.001" : format_fixed(t.p_two_sided, 3);
  return p + (t.p_two_sided < 0.05 ? " ★" : "");
}

const Getter kViews = [](const Run& r) { return r.views; };
const Getter kMovement = [](const Run& r) { return r.movement_m; };
const Getter kTime = [](const Run& r) { return r.plan_seconds; };
const Getter kShare1 = [](const Run& r) { return r.proxies.share_seen_by_1; };
const Getter kShare2 = [](const Run& r) { return r.proxies.share_seen_by_2; };
const Getter kShareAlpha = [](const Run& r) { return r.proxies.share_seen_by_alpha; };
const Getter kBaseline = [](const Run& r) { return r.proxies.mean_widest_baseline_degrees; };
const Getter kMinNn = [](const Run& r) {
  return r.proxies.min_nearest_view_distance * r.proxies.metres_per_unit;
};
const Getter kMeanNn = [](const Run& r) {
  return r.proxies.mean_nearest_view_distance * r.proxies.metres_per_unit;
};
const Getter kPsnr = [](const Run& r) { return r.psnr.value_or(NAN); };
const Getter kSsim = [](const Run& r) { return r.ssim.value_or(NAN); };

std::string paper_value(const double (&values)[7], int alpha, int decimals) {
  return alpha >= 1 && alpha <= 7 ? format_fixed(values[alpha - 1], decimals) : "-";
}

// Table I's image-metric columns of one alpha (with image metrics on).
void add_image_columns(std::vector<std::string>& row, const std::vector<Run>& runs, int a,
                       bool first) {
  row.push_back(mean_sd(values_of(per_object(runs, "ours", a, kPsnr)), 2));
  row.push_back(paper_value(kPaperPsnr, a, 2));
  row.push_back(mean_sd(values_of(per_object(runs, "ours", a, kSsim)), 4));
  row.push_back(paper_value(kPaperSsim, a, 4));
  if (first) {
    row.push_back("-");
    row.push_back("-");
    return;
  }
  row.push_back(
      p_value(paired(per_object(runs, "ours", a, kPsnr), per_object(runs, "ours", a - 1, kPsnr))));
  row.push_back(
      p_value(paired(per_object(runs, "ours", a, kSsim), per_object(runs, "ours", a - 1, kSsim))));
}

std::string mean_cell(const std::vector<Run>& runs, const char* experiment, int a,
                      const Getter& get, int decimals) {
  const auto v = values_of(per_object(runs, experiment, a, get));
  return v.empty() ? "-" : format_fixed(mean_of(v), decimals);
}

std::string latex_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '%' || c == '&' || c == '#' || c == '_') out += '\\';
    out += c;
  }
  std::string r;
  for (std::size_t i = 0; i < out.size(); ++i) {  // UTF-8 symbols used in the tables
    if (out.compare(i, 2, "±") == 0) {
      r += "$\\pm$";
      ++i;
    } else if (out.compare(i, 3, "★") == 0) {
      r += "$^\\star$";
      i += 2;
    } else if (out.compare(i, 2, "≥") == 0) {
      r += "$\\geq$";
      ++i;
    } else if (out.compare(i, 2, "β") == 0) {
      r += "$\\beta$";
      ++i;
    } else if (out.compare(i, 2, "α") == 0) {
      r += "$\\alpha$";
      ++i;
    } else {
      r += out[i];
    }
  }
  return r;
}

}  // namespace

std::string to_markdown(const Table& t) {
  std::ostringstream out;
  out << "**" << t.caption << "**\n\n|";
  for (const auto& h : t.header) out << ' ' << h << " |";
  out << "\n|";
  for (std::size_t k = 0; k < t.header.size(); ++k) out << (k == 0 ? "---|" : "---:|");
  out << '\n';
  for (const auto& row : t.rows) {
    out << '|';
    for (const auto& c : row) out << ' ' << c << " |";
    out << '\n';
  }
  return out.str();
}

std::string to_latex(const Table& t) {
  std::ostringstream out;
  out << "\\begin{table}[t]\n\\centering\n\\caption{" << latex_escape(t.caption)
      << "}\n\\label{tab:" << t.name << "}\n\\resizebox{\\linewidth}{!}{\n\\begin{tabular}{l"
      << std::string(t.header.size() - 1, 'r') << "}\n\\toprule\n";
  for (std::size_t k = 0; k < t.header.size(); ++k)
    out << (k ? " & " : "") << latex_escape(t.header[k]);
  out << " \\\\\n\\midrule\n";
  for (const auto& row : t.rows) {
    for (std::size_t k = 0; k < row.size(); ++k) out << (k ? " & " : "") << latex_escape(row[k]);
    out << " \\\\\n";
  }
  out << "\\bottomrule\n\\end{tabular}}\n\\end{table}\n";
  return out.str();
}

std::vector<Table> paper_tables(const std::vector<Run>& runs, const PaperConfig& c) {
  std::vector<Table> tables;
  const bool images = c.image_metrics;
  const std::string image_note =
      images ? " PSNR (dB) / SSIM: a CPU radiance field trained on the planned views of the true "
               "mesh, means over " +
                   std::to_string(c.evaluation.test_views.count) + " novel views at " +
                   std::to_string(c.evaluation.width) + "x" + std::to_string(c.evaluation.height) +
                   " (the paper: Instant-NGP, 100 views, 640x480, generated priors)."
             : std::string();
  if (c.has_part("table1")) {
    Table t;
    t.name = "table1_alpha";
    t.caption =
        "Table I analogue: multi-view constraints, alpha 1-7, over the public meshes (mean ± sd "
        "over objects). "
        "Coverage columns are geometric proxies on the true mesh (share of exposed voxels seen by "
        ">= k planned views; "
        "mean widest baseline between two views of a voxel), not PSNR/SSIM. p: paired t-test "
        "against the previous "
        "alpha (★: p < 0.05)." +
        image_note;
    t.header = {"α",
                "views",
                "paper views",
                "movement (m)",
                "paper movement (m)",
                "planning time (s)",
                "seen ≥ 1",
                "seen ≥ 2",
                "seen ≥ α",
                "widest baseline (deg)",
                "p seen ≥ 2",
                "p baseline"};
    if (images)
      t.header.insert(t.header.end(),
                      {"PSNR", "paper PSNR", "SSIM", "paper SSIM", "p PSNR", "p SSIM"});
    for (int a : c.alphas) {
      auto views = per_object(runs, "ours", a, kViews);
      std::vector<std::string> row{std::to_string(a),
                                   mean_sd(values_of(views), 1),
                                   a >= 1 && a <= 7 ? format_fixed(kPaperViews[a - 1], 1) : "-",
                                   mean_sd(values_of(per_object(runs, "ours", a, kMovement)), 3),
                                   a >= 1 && a <= 7 ? format_fixed(kPaperMovementM[a - 1], 3) : "-",
                                   mean_sd(values_of(per_object(runs, "ours", a, kTime)), 2),
                                   mean_sd(values_of(per_object(runs, "ours", a, kShare1)), 3),
                                   mean_sd(values_of(per_object(runs, "ours", a, kShare2)), 3),
                                   mean_sd(values_of(per_object(runs, "ours", a, kShareAlpha)), 3),
                                   mean_sd(values_of(per_object(runs, "ours", a, kBaseline)), 1)};
      if (a == c.alphas.front()) {
        row.push_back("-");
        row.push_back("-");
      } else {
        row.push_back(p_value(paired(per_object(runs, "ours", a, kShare2),
                                     per_object(runs, "ours", a - 1, kShare2))));
        row.push_back(p_value(paired(per_object(runs, "ours", a, kBaseline),
                                     per_object(runs, "ours", a - 1, kBaseline))));
      }
      if (images) add_image_columns(row, runs, a, a == c.alphas.front());
      t.rows.push_back(row);
    }
    tables.push_back(t);
  }
  if (c.has_part("ablation")) {
    Table t;
    t.name = "ablation_beta";
    t.caption =
        "Distance-constraint ablation: the beta of the search (β*) versus beta = 0, mean ± sd over "
        "objects. "
        "Nearest-neighbour distances of the chosen views in metres; coverage proxies on the true "
        "mesh. "
        "p: paired t-test of the minimum nearest-neighbour distance (★: p < 0.05)." +
        (images ? image_note + " p PSNR: paired t-test of PSNR, β* against β = 0." : "");
    t.header = {"α",
                "β*",
                "views β*",
                "views β=0",
                "min NN β* (m)",
                "min NN β=0 (m)",
                "mean NN β* (m)",
                "mean NN β=0 (m)",
                "seen ≥ α β*",
                "seen ≥ α β=0",
                "baseline β* (deg)",
                "baseline β=0 (deg)",
                "p min NN"};
    if (images)
      t.header.insert(t.header.end(),
                      {"PSNR β*", "PSNR β=0", "SSIM β*", "SSIM β=0", "p PSNR", "p SSIM"});
    const Getter beta = [](const Run& r) { return r.beta; };
    for (int a : c.alphas) {
      t.rows.push_back({std::to_string(a), mean_sd(values_of(per_object(runs, "ours", a, beta)), 2),
                        mean_sd(values_of(per_object(runs, "ours", a, kViews)), 1),
                        mean_sd(values_of(per_object(runs, "beta0", a, kViews)), 1),
                        mean_sd(values_of(per_object(runs, "ours", a, kMinNn)), 3),
                        mean_sd(values_of(per_object(runs, "beta0", a, kMinNn)), 3),
                        mean_sd(values_of(per_object(runs, "ours", a, kMeanNn)), 3),
                        mean_sd(values_of(per_object(runs, "beta0", a, kMeanNn)), 3),
                        mean_sd(values_of(per_object(runs, "ours", a, kShareAlpha)), 3),
                        mean_sd(values_of(per_object(runs, "beta0", a, kShareAlpha)), 3),
                        mean_sd(values_of(per_object(runs, "ours", a, kBaseline)), 1),
                        mean_sd(values_of(per_object(runs, "beta0", a, kBaseline)), 1),
                        p_value(paired(per_object(runs, "ours", a, kMinNn),
                                       per_object(runs, "beta0", a, kMinNn)))});
      if (images)
        t.rows.back().insert(t.rows.back().end(),
                             {mean_sd(values_of(per_object(runs, "ours", a, kPsnr)), 2),
                              mean_sd(values_of(per_object(runs, "beta0", a, kPsnr)), 2),
                              mean_sd(values_of(per_object(runs, "ours", a, kSsim)), 4),
                              mean_sd(values_of(per_object(runs, "beta0", a, kSsim)), 4),
                              p_value(paired(per_object(runs, "ours", a, kPsnr),
                                             per_object(runs, "beta0", a, kPsnr))),
                              p_value(paired(per_object(runs, "ours", a, kSsim),
                                             per_object(runs, "beta0", a, kSsim)))});
    }
    tables.push_back(t);
  }
  if (c.has_part("baselines")) {
    Table t;
    t.name = "baselines";
    t.caption =
        "Baselines at matched view counts: ours, random (start view + count-1 random candidates, "
        "mean over " +
        std::to_string(c.random_seeds) +
        " seeds) and a fixed hemisphere pattern (PRV-style, the authors' N-view patterns), all "
        "ordered by the same "
        "path solver; mean over objects. Coverage proxies on the true mesh." +
        (images ? image_note + " p: paired t-tests of PSNR, ours against each baseline." : "");
    t.header = {"α",
                "views",
                "movement ours (m)",
                "movement random (m)",
                "movement pattern (m)",
                "seen ≥ 2 ours",
                "seen ≥ 2 random",
                "seen ≥ 2 pattern",
                "seen ≥ α ours",
                "seen ≥ α random",
                "seen ≥ α pattern",
                "p seen ≥ α ours vs random"};
    if (images)
      t.header.insert(t.header.end(),
                      {"PSNR ours", "PSNR random", "PSNR pattern", "SSIM ours", "SSIM random",
                       "SSIM pattern", "p PSNR vs random", "p PSNR vs pattern"});
    for (int a : c.alphas) {
      t.rows.push_back(
          {std::to_string(a), mean_sd(values_of(per_object(runs, "ours", a, kViews)), 1),
           format_fixed(mean_of(values_of(per_object(runs, "ours", a, kMovement))), 3),
           format_fixed(mean_of(values_of(per_object(runs, "random", a, kMovement))), 3),
           format_fixed(mean_of(values_of(per_object(runs, "pattern", a, kMovement))), 3),
           format_fixed(mean_of(values_of(per_object(runs, "ours", a, kShare2))), 3),
           format_fixed(mean_of(values_of(per_object(runs, "random", a, kShare2))), 3),
           format_fixed(mean_of(values_of(per_object(runs, "pattern", a, kShare2))), 3),
           format_fixed(mean_of(values_of(per_object(runs, "ours", a, kShareAlpha))), 3),
           format_fixed(mean_of(values_of(per_object(runs, "random", a, kShareAlpha))), 3),
           format_fixed(mean_of(values_of(per_object(runs, "pattern", a, kShareAlpha))), 3),
           p_value(paired(per_object(runs, "ours", a, kShareAlpha),
                          per_object(runs, "random", a, kShareAlpha)))});
      if (images)
        t.rows.back().insert(
            t.rows.back().end(),
            {mean_cell(runs, "ours", a, kPsnr, 2), mean_cell(runs, "random", a, kPsnr, 2),
             mean_cell(runs, "pattern", a, kPsnr, 2), mean_cell(runs, "ours", a, kSsim, 4),
             mean_cell(runs, "random", a, kSsim, 4), mean_cell(runs, "pattern", a, kSsim, 4),
             p_value(
                 paired(per_object(runs, "ours", a, kPsnr), per_object(runs, "random", a, kPsnr))),
             p_value(paired(per_object(runs, "ours", a, kPsnr),
                            per_object(runs, "pattern", a, kPsnr)))});
    }
    tables.push_back(t);
  }
  if (c.has_part("prior")) {
    Table t;
    t.name = "prior_quality";
    t.caption = "Prior quality (the paper's failure case): plans at alpha " +
                std::to_string(c.prior_alpha) +
                " from the true mesh and from degraded priors (a part cut away, surface noise, "
                "coarse blobby "
                "geometry), all evaluated on the true mesh; mean ± sd over objects. p: paired "
                "t-test of seen ≥ α "
                "against planning on the truth (★: p < 0.05)." +
                (images ? image_note + " p PSNR: paired t-test of PSNR against the truth." : "");
    t.header = {"prior",    "views",    "movement (m)",          "seen ≥ 1",
                "seen ≥ 2", "seen ≥ α", "widest baseline (deg)", "p seen ≥ α"};
    if (images) t.header.insert(t.header.end(), {"PSNR", "p PSNR"});
    const auto truth_psnr = per_object(runs, "ours", c.prior_alpha, kPsnr);
    const auto truth_share = per_object(runs, "ours", c.prior_alpha, kShareAlpha);
    t.rows.push_back(
        {"true mesh", mean_sd(values_of(per_object(runs, "ours", c.prior_alpha, kViews)), 1),
         mean_sd(values_of(per_object(runs, "ours", c.prior_alpha, kMovement)), 3),
         mean_sd(values_of(per_object(runs, "ours", c.prior_alpha, kShare1)), 3),
         mean_sd(values_of(per_object(runs, "ours", c.prior_alpha, kShare2)), 3),
         mean_sd(values_of(truth_share), 3),
         mean_sd(values_of(per_object(runs, "ours", c.prior_alpha, kBaseline)), 1), "-"});
    if (images) t.rows.back().insert(t.rows.back().end(), {mean_sd(values_of(truth_psnr), 2), "-"});
    for (const std::string& spec : c.degradations) {
      const auto share = per_object(runs, "prior", c.prior_alpha, kShareAlpha, spec);
      t.rows.push_back(
          {spec, mean_sd(values_of(per_object(runs, "prior", c.prior_alpha, kViews, spec)), 1),
           mean_sd(values_of(per_object(runs, "prior", c.prior_alpha, kMovement, spec)), 3),
           mean_sd(values_of(per_object(runs, "prior", c.prior_alpha, kShare1, spec)), 3),
           mean_sd(values_of(per_object(runs, "prior", c.prior_alpha, kShare2, spec)), 3),
           mean_sd(values_of(share), 3),
           mean_sd(values_of(per_object(runs, "prior", c.prior_alpha, kBaseline, spec)), 1),
           p_value(paired(share, truth_share))});
      if (images) {
        const auto psnr = per_object(runs, "prior", c.prior_alpha, kPsnr, spec);
        t.rows.back().insert(t.rows.back().end(),
                             {mean_sd(values_of(psnr), 2), p_value(paired(psnr, truth_psnr))});
      }
    }
    tables.push_back(t);
  }
  return tables;
}

std::vector<std::pair<std::string, std::string>> figure_data(const std::vector<Run>& runs,
                                                             const PaperConfig& c) {
  std::vector<std::pair<std::string, std::string>> files;
  std::ostringstream alpha;
  alpha << "# alpha views_mean views_sd paper_views movement_mean movement_sd paper_movement "
           "random_movement "
           "pattern_movement beta0_views share2_ours share2_beta0 share2_random share2_pattern "
           "shareA_ours shareA_beta0 "
           "shareA_random shareA_pattern minnn_ours minnn_beta0 baseline_ours baseline_beta0\n";
  for (int a : c.alphas) {
    auto m = [&](const char* e, const Getter& g) {
      return format_double(mean_of(values_of(per_object(runs, e, a, g))));
    };
    auto sd = [&](const char* e, const Getter& g) {
      return format_double(standard_deviation_of(values_of(per_object(runs, e, a, g))));
    };
    alpha << a << ' ' << m("ours", kViews) << ' ' << sd("ours", kViews) << ' '
          << (a <= 7 ? kPaperViews[a - 1] : NAN) << ' ' << m("ours", kMovement) << ' '
          << sd("ours", kMovement) << ' ' << (a <= 7 ? kPaperMovementM[a - 1] : NAN) << ' '
          << m("random", kMovement) << ' ' << m("pattern", kMovement) << ' ' << m("beta0", kViews)
          << ' ' << m("ours", kShare2) << ' ' << m("beta0", kShare2) << ' ' << m("random", kShare2)
          << ' ' << m("pattern", kShare2) << ' ' << m("ours", kShareAlpha) << ' '
          << m("beta0", kShareAlpha) << ' ' << m("random", kShareAlpha) << ' '
          << m("pattern", kShareAlpha) << ' ' << m("ours", kMinNn) << ' ' << m("beta0", kMinNn)
          << ' ' << m("ours", kBaseline) << ' ' << m("beta0", kBaseline) << '\n';
  }
  files.emplace_back("alpha.dat", alpha.str());
  std::ostringstream prior;
  prior << "# prior share1 share2 shareA (means over objects, plans at alpha " << c.prior_alpha
        << ", evaluated on the truth)\n";
  auto line = [&](const std::string& label, const char* e, const std::string& variant) {
    auto m = [&](const Getter& g) {
      return format_double(mean_of(values_of(per_object(runs, e, c.prior_alpha, g, variant))));
    };
    prior << '"' << label << "\" " << m(kShare1) << ' ' << m(kShare2) << ' ' << m(kShareAlpha)
          << '\n';
  };
  line("true mesh", "ours", "*");
  for (const auto& spec : c.degradations) line(spec, "prior", spec);
  files.emplace_back("prior.dat", prior.str());
  return files;
}

}  // namespace osvp::paper
