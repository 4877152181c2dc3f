#include "em_comparison.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <vector>

namespace autochroma::bench::em {
namespace {

std::map<std::string, FitRecord>& fits() {
  static std::map<std::string, FitRecord> records;
  return records;
}

std::string key(const char* what, int k) {
  return std::string(what) + "/" + std::to_string(k);
}

std::string key(const char* what, int k, int e) {
  return key(what, k) + "/" + std::to_string(e);
}

std::optional<double> perIteration(const char* what, int k, int short_e, int long_e) {
  const auto lo = medianFitSeconds(key(what, k, short_e));
  const auto hi = medianFitSeconds(key(what, k, long_e));
  if (!lo || !hi) return std::nullopt;
  return (*hi - *lo) / (long_e - short_e);
}

std::string seconds(std::optional<double> s) {
  if (!s) return "-";
  char buf[32];
  if (*s >= 1.0) {
    std::snprintf(buf, sizeof buf, "%.2f s", *s);
  } else {
    std::snprintf(buf, sizeof buf, "%.1f ms", *s * 1e3);
  }
  return buf;
}

// How many times slower `other` is than `ours`: > 1 means ours is faster.
std::string ratio(std::optional<double> other, std::optional<double> ours) {
  if (!other || !ours || !(*ours > 0.0)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1fx", *other / *ours);
  return buf;
}

}  // namespace

double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void recordFit(const std::string& name, double cpu_s, double mean_ll, int e_steps) {
  FitRecord& r = fits()[name];
  r.cpu_s.push_back(cpu_s);
  r.mean_ll = mean_ll;
  r.e_steps = e_steps;
}

const FitRecord* findFit(const std::string& name) {
  const auto it = fits().find(name);
  return it == fits().end() ? nullptr : &it->second;
}

std::optional<double> medianFitSeconds(const std::string& name) {
  const FitRecord* r = findFit(name);
  if (!r || r->cpu_s.empty()) return std::nullopt;
  std::vector<double> v = r->cpu_s;
  std::sort(v.begin(), v.end());
  const size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

base::Status writeSamplesNpy(const freespace::SampleMatrix& x, const std::string& path) {
  static_assert(std::endian::native == std::endian::little, "the header says <f8");
  std::string header = "{'descr': '<f8', 'fortran_order': False, 'shape': (" +
                       std::to_string(x.cols()) + ", " + std::to_string(x.rows()) + "), }";
  // Magic (6), version (2), header length (2), header and its '\n': a multiple of 64.
  const size_t unpadded = 10 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header.push_back('\n');
  const auto length = static_cast<uint16_t>(header.size());
  const char preamble[] = {'\x93',
                           'N',
                           'U',
                           'M',
                           'P',
                           'Y',
                           1,
                           0,
                           static_cast<char>(length & 0xff),
                           static_cast<char>(length >> 8)};
  // The column-major d x N matrix is N x d in C order.
  const Eigen::MatrixXd columns = x;
  std::ofstream out(path, std::ios::binary);
  out.write(preamble, sizeof preamble);
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  out.write(reinterpret_cast<const char*>(columns.data()),
            static_cast<std::streamsize>(columns.size() * sizeof(double)));
  out.close();
  if (!out) return base::Error{path + ": cannot write"};
  return base::Ok{};
}

base::Expected<SklearnBaseline> readSklearnBaseline(const std::string& path) {
  std::ifstream in(path);
  if (!in) return base::Error{path + ": cannot open"};
  SklearnBaseline b;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      b.header = line.substr(std::min<size_t>(2, line.size()));
      continue;
    }
    std::istringstream fields(line);
    std::string kind;
    int k = 0;
    double wall_s = 0;
    SklearnBaseline::Fit fit;
    fields >> kind >> k;
    if (kind == "default") {
      fields >> fit.cpu_s >> wall_s >> fit.e_steps >> fit.mean_ll;
      if (fields) b.defaults[k] = fit;
    } else if (kind == "fixed") {
      fields >> fit.e_steps >> fit.cpu_s >> wall_s >> fit.mean_ll;
      if (fields) b.fixed[{k, fit.e_steps}] = fit;
    } else {
      fields.setstate(std::ios::failbit);
    }
    if (!fields) {
      return base::Error{path + ":" + std::to_string(number) +
                         ": expected 'default K cpu_s wall_s e_steps mean_ll' or "
                         "'fixed K e_steps cpu_s wall_s mean_ll'"};
    }
  }
  return b;
}

void printComparison(std::ostream& out, std::span<const int> ks, int short_e, int long_e,
                     const SklearnBaseline* sk) {
  out << "\nEM on the same samples, medians of CPU time per fit. Ratios: how many times slower\n"
      << "the other is than ours. iters: E-steps of the whole fit, all restarts (sklearn's\n"
      << "include its final one). ours@sk: our EM with sklearn's defaults (one start,\n"
      << "tolerance 1e-3, plain EM). Per iteration: (fit of " << long_e << " E-steps - fit of "
      << short_e << ") / " << long_e - short_e << ", one start.\n";
  if (sk) out << "scikit-learn: " << sk->header << "\n";
  char line[240];
  std::snprintf(line, sizeof line,
                "  %-4s %9s %5s %9s %5s %6s | %9s %5s %6s | %9s %9s %9s %7s %7s\n", "K", "ours",
                "iters", "sklearn", "iters", "ratio", "ours@sk", "iters", "ratio", "ours/it",
                "opencv/it", "sklrn/it", "opencv", "sklearn");
  out << line;
  for (int k : ks) {
    const FitRecord* ours = findFit(key("ours-default", k));
    const FitRecord* at_sk = findFit(key("ours-sklearn-settings", k));
    std::optional<double> sk_fit;
    std::optional<double> sk_per;
    std::string sk_iters = "-";
    if (sk) {
      if (const auto it = sk->defaults.find(k); it != sk->defaults.end()) {
        sk_fit = it->second.cpu_s;
        sk_iters = std::to_string(it->second.e_steps);
      }
      const auto lo = sk->fixed.find({k, short_e});
      const auto hi = sk->fixed.find({k, long_e});
      if (lo != sk->fixed.end() && hi != sk->fixed.end()) {
        sk_per = (hi->second.cpu_s - lo->second.cpu_s) / (long_e - short_e);
      }
    }
    const auto ours_fit = medianFitSeconds(key("ours-default", k));
    const auto at_sk_fit = medianFitSeconds(key("ours-sklearn-settings", k));
    const auto ours_per = perIteration("ours-fixed", k, short_e, long_e);
    const auto cv_per = perIteration("opencv-fixed", k, short_e, long_e);
    auto iters = [](const FitRecord* r) { return r ? std::to_string(r->e_steps) : "-"; };
    std::snprintf(
        line, sizeof line, "  K=%-2d %9s %5s %9s %5s %6s | %9s %5s %6s | %9s %9s %9s %7s %7s\n", k,
        seconds(ours_fit).c_str(), iters(ours).c_str(), seconds(sk_fit).c_str(), sk_iters.c_str(),
        ratio(sk_fit, ours_fit).c_str(), seconds(at_sk_fit).c_str(), iters(at_sk).c_str(),
        ratio(sk_fit, at_sk_fit).c_str(), seconds(ours_per).c_str(), seconds(cv_per).c_str(),
        seconds(sk_per).c_str(), ratio(cv_per, ours_per).c_str(), ratio(sk_per, ours_per).c_str());
    out << line;
  }

  out << "\nMean log-likelihood per sample of those fits (each from its own k-means start)\n";
  std::snprintf(line, sizeof line, "  %-4s %11s %11s %11s | %11s %11s %11s  (%d E-steps)\n", "K",
                "ours", "sklearn", "ours@sk", "ours", "opencv", "sklearn", long_e);
  out << line;
  auto ll = [](std::optional<double> v) {
    if (!v) return std::string("-");
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.7f", *v);
    return std::string(buf);
  };
  auto fitLl = [](const std::string& name) {
    const FitRecord* r = findFit(name);
    return r ? std::optional<double>(r->mean_ll) : std::nullopt;
  };
  for (int k : ks) {
    std::optional<double> sk_default;
    std::optional<double> sk_fixed;
    if (sk) {
      if (const auto it = sk->defaults.find(k); it != sk->defaults.end()) {
        sk_default = it->second.mean_ll;
      }
      if (const auto it = sk->fixed.find({k, long_e}); it != sk->fixed.end()) {
        sk_fixed = it->second.mean_ll;
      }
    }
    std::snprintf(line, sizeof line, "  K=%-2d %11s %11s %11s | %11s %11s %11s\n", k,
                  ll(fitLl(key("ours-default", k))).c_str(), ll(sk_default).c_str(),
                  ll(fitLl(key("ours-sklearn-settings", k))).c_str(),
                  ll(fitLl(key("ours-fixed", k, long_e))).c_str(),
                  ll(fitLl(key("opencv-fixed", k, long_e))).c_str(), ll(sk_fixed).c_str());
    out << line;
  }
}

}  // namespace autochroma::bench::em
