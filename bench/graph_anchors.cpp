// The ordering and partitioning benchmark's anchors: Boost.Graph RCM and Sloan, METIS NodeND,
// METIS k-way and recursive, Scotch (one thread), on the graph files of graph_rs.
//   graph_anchors order boost-rcm|boost-sloan|metis-nd FILE REPS
//       prints `TOOL GRAPH bandwidth profile seconds`
//   graph_anchors part metis-kway|metis-rb|scotch FILE K REPS
//       prints `TOOL GRAPH K cut volume imbalance seconds`
// Metrics are computed here with the definitions umesh uses (profile: sum over rows of the
// distance to the row's first entry); times are medians of REPS in-process runs.
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/cuthill_mckee_ordering.hpp>
#include <boost/graph/sloan_ordering.hpp>
#include <metis.h>
extern "C" {
#include <scotch/scotch.h>
}
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

struct G {
  int64_t n = 0;
  std::vector<int32_t> xadj, adj;
};

static G read_graph(const char *path) {
  std::ifstream f(path, std::ios::binary);
  uint64_t n = 0, nnz = 0;
  f.read(reinterpret_cast<char *>(&n), 8);
  f.read(reinterpret_cast<char *>(&nnz), 8);
  G g;
  g.n = (int64_t)n;
  g.xadj.resize(n + 1);
  g.adj.resize(nnz);
  f.read(reinterpret_cast<char *>(g.xadj.data()), 4 * (n + 1));
  f.read(reinterpret_cast<char *>(g.adj.data()), 4 * nnz);
  if (!f) {
    std::fprintf(stderr, "%s: truncated graph file\n", path);
    std::exit(2);
  }
  return g;
}

static std::string stem(std::string p) {
  auto s = p.find_last_of('/');
  if (s != std::string::npos) p = p.substr(s + 1);
  auto d = p.find_last_of('.');
  return d == std::string::npos ? p : p.substr(0, d);
}

static double median(std::vector<double> t) {
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

template <class F> static double timed(F f) {
  auto a = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
}

// perm: new -> old.
static void print_order(const char *tool, const char *file, const G &g,
                        const std::vector<int64_t> &perm, double sec) {
  std::vector<int64_t> pos(g.n);
  for (int64_t i = 0; i < g.n; ++i) pos[perm[i]] = i;
  int64_t band = 0, profile = 0;
  for (int64_t v = 0; v < g.n; ++v) {
    int64_t low = pos[v];
    for (int32_t i = g.xadj[v]; i < g.xadj[v + 1]; ++i) {
      int64_t pu = pos[g.adj[i]];
      band = std::max<int64_t>(band, pu > pos[v] ? pu - pos[v] : pos[v] - pu);
      low = std::min(low, pu);
    }
    profile += pos[v] - low;
  }
  std::printf("%s %s %lld %lld %.4f\n", tool, stem(file).c_str(), (long long)band,
              (long long)profile, sec);
}

static void print_part(const char *tool, const char *file, const G &g, int k,
                       const std::vector<int64_t> &part, double sec) {
  int64_t cut = 0, volume = 0;
  std::vector<int64_t> w(k, 0);
  std::vector<int64_t> seen;
  for (int64_t v = 0; v < g.n; ++v) {
    w[part[v]]++;
    seen.clear();
    for (int32_t i = g.xadj[v]; i < g.xadj[v + 1]; ++i) {
      int64_t q = part[g.adj[i]];
      if (q == part[v]) continue;
      if (g.adj[i] > v) cut++;
      if (std::find(seen.begin(), seen.end(), q) == seen.end()) seen.push_back(q);
    }
    volume += (int64_t)seen.size();
  }
  double imb = (double)*std::max_element(w.begin(), w.end()) * k / (double)g.n - 1.0;
  std::printf("%s %s %d %lld %lld %.4f %.4f\n", tool, stem(file).c_str(), k, (long long)cut,
              (long long)volume, imb, sec);
}

using BoostGraph = boost::adjacency_list<
    boost::setS, boost::vecS, boost::undirectedS,
    boost::property<boost::vertex_color_t, boost::default_color_type,
                    boost::property<boost::vertex_degree_t, int,
                                    boost::property<boost::vertex_priority_t, double>>>>;

static BoostGraph to_boost(const G &g) {
  BoostGraph b(g.n);
  for (int64_t v = 0; v < g.n; ++v)
    for (int32_t i = g.xadj[v]; i < g.xadj[v + 1]; ++i)
      if (g.adj[i] > v) boost::add_edge(v, g.adj[i], b);
  return b;
}

int main(int argc, char **argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: graph_anchors order|part TOOL FILE [K] REPS\n");
    return 2;
  }
  std::string cmd = argv[1], tool = argv[2];
  const char *file = argv[3];
  G g = read_graph(file);
  if (cmd == "order") {
    int reps = std::atoi(argv[4]);
    std::vector<double> t;
    std::vector<int64_t> perm(g.n);
    if (tool == "metis-nd") {
      std::vector<idx_t> xadj(g.xadj.begin(), g.xadj.end()), adj(g.adj.begin(), g.adj.end());
      std::vector<idx_t> p(g.n), ip(g.n);
      idx_t n = (idx_t)g.n;
      for (int r = 0; r < reps; ++r)
        t.push_back(timed([&] { METIS_NodeND(&n, xadj.data(), adj.data(), nullptr, nullptr, p.data(), ip.data()); }));
      for (int64_t i = 0; i < g.n; ++i) perm[i] = p[i];
    } else {
      BoostGraph b = to_boost(g);
      auto deg = boost::get(boost::vertex_degree, b);
      for (auto v : boost::make_iterator_range(boost::vertices(b))) deg[v] = (int)boost::degree(v, b);
      std::vector<BoostGraph::vertex_descriptor> order(g.n);
      for (int r = 0; r < reps; ++r) {
        if (tool == "boost-rcm") {
          t.push_back(timed([&] {
            boost::cuthill_mckee_ordering(b, order.rbegin(), boost::get(boost::vertex_color, b), deg);
          }));
        } else if (tool == "boost-sloan") {
          t.push_back(timed([&] {
            boost::sloan_ordering(b, order.begin(), boost::get(boost::vertex_color, b), deg,
                                  boost::get(boost::vertex_priority, b));
          }));
        } else {
          std::fprintf(stderr, "unknown tool %s\n", tool.c_str());
          return 2;
        }
      }
      for (int64_t i = 0; i < g.n; ++i) perm[i] = (int64_t)order[i];
    }
    print_order(tool.c_str(), file, g, perm, median(t));
    return 0;
  }
  int k = std::atoi(argv[4]);
  int reps = std::atoi(argv[5]);
  std::vector<double> t;
  std::vector<int64_t> part(g.n);
  if (tool == "metis-kway" || tool == "metis-rb") {
    std::vector<idx_t> xadj(g.xadj.begin(), g.xadj.end()), adj(g.adj.begin(), g.adj.end());
    std::vector<idx_t> p(g.n);
    idx_t n = (idx_t)g.n, ncon = 1, nparts = k, objval = 0;
    idx_t options[METIS_NOPTIONS];
    METIS_SetDefaultOptions(options);
    for (int r = 0; r < reps; ++r)
      t.push_back(timed([&] {
        if (tool == "metis-kway")
          METIS_PartGraphKway(&n, &ncon, xadj.data(), adj.data(), nullptr, nullptr, nullptr, &nparts,
                              nullptr, nullptr, options, &objval, p.data());
        else
          METIS_PartGraphRecursive(&n, &ncon, xadj.data(), adj.data(), nullptr, nullptr, nullptr,
                                   &nparts, nullptr, nullptr, options, &objval, p.data());
      }));
    for (int64_t i = 0; i < g.n; ++i) part[i] = p[i];
  } else if (tool == "scotch") {
    std::vector<SCOTCH_Num> xadj(g.xadj.begin(), g.xadj.end()), adj(g.adj.begin(), g.adj.end());
    std::vector<SCOTCH_Num> p(g.n);
    SCOTCH_Graph graph, bound;
    SCOTCH_Context ctx;
    SCOTCH_graphInit(&graph);
    SCOTCH_graphBuild(&graph, 0, (SCOTCH_Num)g.n, xadj.data(), nullptr, nullptr, nullptr,
                      (SCOTCH_Num)g.adj.size(), adj.data(), nullptr);
    SCOTCH_contextInit(&ctx);
    SCOTCH_contextThreadSpawn(&ctx, 1, nullptr);
    SCOTCH_graphInit(&bound);
    SCOTCH_contextBindGraph(&ctx, &graph, &bound);
    for (int r = 0; r < reps; ++r) {
      SCOTCH_Strat strat;
      SCOTCH_stratInit(&strat);
      SCOTCH_stratGraphMapBuild(&strat, SCOTCH_STRATDEFAULT, k, 0.03);
      t.push_back(timed([&] { SCOTCH_graphPart(&bound, k, &strat, p.data()); }));
      SCOTCH_stratExit(&strat);
    }
    SCOTCH_graphExit(&bound);
    SCOTCH_contextExit(&ctx);
    SCOTCH_graphExit(&graph);
    for (int64_t i = 0; i < g.n; ++i) part[i] = p[i];
  } else {
    std::fprintf(stderr, "unknown tool %s\n", tool.c_str());
    return 2;
  }
  print_part(tool.c_str(), file, g, k, part, median(t));
  return 0;
}
