/* A distributed finite-volume solve with umesh deciding the partition and the schedule, and
 * MPI moving the data.
 *
 * Rank 0 meshes a plate with a hole (30-degree quality mesh), partitions its triangles into
 * one part per rank, builds each part's one-layer halo and the communication rounds, and
 * sends every rank its part: owned cells, ghost cells, each owned cell's neighbours in local
 * numbers, and the send and receive lists. The ranks then run Jacobi sweeps of a cell-centred
 * Laplacian, u_t <- (b_t + sum of neighbours' u) / (degree_t + 1), exchanging ghost values
 * round by round (in each round a rank talks to at most one other). Rank 0 finally gathers
 * the owned values and checks that they equal its own serial sweeps bit for bit.
 *
 *   mpiexec -n 4 ./mpi_halo_jacobi [sweeps]
 */
#include <umesh.h>

#include <math.h>
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { TAG_SIZES = 1, TAG_INTS, TAG_DOUBLES, TAG_RESULT, TAG_HALO };

static void die(const char *what, umesh_status s) {
  fprintf(stderr, "%s failed (%d): %s\n", what, (int)s, umesh_last_error_message());
  MPI_Abort(MPI_COMM_WORLD, 1);
}

/* One rank's share: the sizes, then one int array and one double array. */
typedef struct {
  int num_local, num_owned, num_neighbours, num_rounds;
  int *ints; /* items[num_local] | nbr_offsets[num_owned+1] | nbrs | parts | send_off | send | recv_off | recv | partner[num_rounds] */
  int num_ints;
  double *b; /* num_owned sources */
} share;

static int *push(int *dst, const int *src, int n) {
  memcpy(dst, src, sizeof(int) * (size_t)n);
  return dst + n;
}

int main(int argc, char **argv) {
  MPI_Init(&argc, &argv);
  int rank, size;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  int sweeps = argc > 1 ? atoi(argv[1]) : 20;

  double *serial = NULL;
  int num_triangles = 0;
  share mine;
  memset(&mine, 0, sizeof mine);
  if (rank == 0) {
    double pts[] = {0, 0, 2, 0, 2, 1, 0, 1, 0.8, 0.3, 1.2, 0.3, 1.2, 0.7, 0.8, 0.7};
    int32_t segs[] = {0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4};
    double hole[] = {1.0, 0.5};
    umesh_pslg in;
    memset(&in, 0, sizeof in);
    in.points = pts;
    in.num_points = 8;
    in.segments = segs;
    in.num_segments = 8;
    in.holes = hole;
    in.num_holes = 1;
    umesh_triangulate_options o = umesh_triangulate_options_default();
    o.min_angle_deg = 30;
    o.max_area = 2e-4;
    umesh_mesh *m = NULL;
    umesh_status s = umesh_triangulate(&in, &o, &m);
    if (s != UMESH_OK) die("umesh_triangulate", s);
    num_triangles = umesh_mesh_num_triangles(m);
    int32_t *part = malloc(sizeof(int32_t) * (size_t)num_triangles);
    if ((s = umesh_partition(m, size, NULL, part)) != UMESH_OK) die("umesh_partition", s);
    umesh_graph *g = NULL;
    if ((s = umesh_mesh_graph(m, UMESH_GRAPH_DUAL, &g)) != UMESH_OK) die("umesh_mesh_graph", s);
    umesh_csr dual;
    umesh_graph_view(g, &dual);
    umesh_schedule *sched = NULL;
    if ((s = umesh_schedule_new(&dual, size, part, &sched)) != UMESH_OK) die("umesh_schedule_new", s);
    umesh_halo *halo = NULL;
    if ((s = umesh_halo_new(m, size, part, 1, &halo)) != UMESH_OK) die("umesh_halo_new", s);
    int rounds = umesh_schedule_num_rounds(sched);
    umesh_partition_metrics pm;
    umesh_graph_partition_metrics(&dual, size, part, &pm);
    printf("%d triangles in %d parts: edge cut %lld, imbalance %.2f%%; %d rounds (max degree %d)\n",
           num_triangles, size, (long long)pm.edge_cut, 100 * pm.imbalance, rounds,
           umesh_schedule_max_degree(sched));

    /* Sources at the centroids, and the serial sweeps. */
    const double *xy = umesh_mesh_coords(m);
    const int32_t *tri = umesh_mesh_triangles(m);
    double *b = malloc(sizeof(double) * (size_t)num_triangles);
    for (int t = 0; t < num_triangles; ++t) {
      double cx = 0, cy = 0;
      for (int k = 0; k < 3; ++k) {
        cx += xy[2 * tri[3 * t + k]] / 3;
        cy += xy[2 * tri[3 * t + k] + 1] / 3;
      }
      b[t] = sin(3 * cx) * cos(2 * cy) + 0.1;
    }
    serial = calloc((size_t)num_triangles, sizeof(double));
    double *next = malloc(sizeof(double) * (size_t)num_triangles);
    for (int it = 0; it < sweeps; ++it) {
      for (int t = 0; t < num_triangles; ++t) {
        double acc = b[t];
        for (int i = dual.xadj[t]; i < dual.xadj[t + 1]; ++i) acc += serial[dual.adjncy[i]];
        next[t] = acc / (double)(dual.xadj[t + 1] - dual.xadj[t] + 1);
      }
      memcpy(serial, next, sizeof(double) * (size_t)num_triangles);
    }
    free(next);

    /* Each rank's share, sent (rank 0 keeps its own). */
    int *local = malloc(sizeof(int) * (size_t)num_triangles);
    for (int p = 0; p < size; ++p) {
      umesh_halo_lists h;
      if ((s = umesh_halo_triangles(halo, p, &h)) != UMESH_OK) die("umesh_halo_triangles", s);
      for (int i = 0; i < num_triangles; ++i) local[i] = -1;
      for (int i = 0; i < h.num_items; ++i) local[h.items[i]] = i;
      int nn = 0;
      for (int i = 0; i < h.num_owned; ++i) nn += dual.xadj[h.items[i] + 1] - dual.xadj[h.items[i]];
      int nsend = h.send_offsets[h.num_neighbours], nrecv = h.recv_offsets[h.num_neighbours];
      share sh;
      sh.num_local = h.num_items;
      sh.num_owned = h.num_owned;
      sh.num_neighbours = h.num_neighbours;
      sh.num_rounds = rounds;
      sh.num_ints = h.num_items + h.num_owned + 1 + nn + h.num_neighbours + 2 * (h.num_neighbours + 1) +
                    nsend + nrecv + rounds;
      sh.ints = malloc(sizeof(int) * (size_t)sh.num_ints);
      sh.b = malloc(sizeof(double) * (size_t)(h.num_owned ? h.num_owned : 1));
      int *w = push(sh.ints, h.items, h.num_items);
      int *offsets = w;
      w += h.num_owned + 1;
      offsets[0] = 0;
      for (int i = 0; i < h.num_owned; ++i) {
        int t = h.items[i];
        for (int e = dual.xadj[t]; e < dual.xadj[t + 1]; ++e) {
          if (local[dual.adjncy[e]] < 0) {
            fprintf(stderr, "part %d: neighbour %d of owned triangle %d is not in its halo\n", p,
                    dual.adjncy[e], t);
            MPI_Abort(MPI_COMM_WORLD, 1);
          }
          *w++ = local[dual.adjncy[e]];
        }
        offsets[i + 1] = (int)(w - offsets - (h.num_owned + 1));
        sh.b[i] = b[t];
      }
      w = push(w, h.neighbour_parts, h.num_neighbours);
      w = push(w, h.send_offsets, h.num_neighbours + 1);
      w = push(w, h.send, nsend);
      w = push(w, h.recv_offsets, h.num_neighbours + 1);
      w = push(w, h.recv, nrecv);
      for (int r = 0; r < rounds; ++r) *w++ = umesh_schedule_partner(sched, r, p);
      if (p == 0) {
        mine = sh;
      } else {
        int sizes[5] = {sh.num_local, sh.num_owned, sh.num_neighbours, sh.num_rounds, sh.num_ints};
        MPI_Send(sizes, 5, MPI_INT, p, TAG_SIZES, MPI_COMM_WORLD);
        MPI_Send(sh.ints, sh.num_ints, MPI_INT, p, TAG_INTS, MPI_COMM_WORLD);
        MPI_Send(sh.b, sh.num_owned, MPI_DOUBLE, p, TAG_DOUBLES, MPI_COMM_WORLD);
        free(sh.ints);
        free(sh.b);
      }
    }
    free(local);
    free(b);
    free(part);
    umesh_halo_free(halo);
    umesh_schedule_free(sched);
    umesh_graph_free(g);
    umesh_mesh_free(m);
  } else {
    int sizes[5];
    MPI_Recv(sizes, 5, MPI_INT, 0, TAG_SIZES, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    mine.num_local = sizes[0];
    mine.num_owned = sizes[1];
    mine.num_neighbours = sizes[2];
    mine.num_rounds = sizes[3];
    mine.num_ints = sizes[4];
    mine.ints = malloc(sizeof(int) * (size_t)mine.num_ints);
    mine.b = malloc(sizeof(double) * (size_t)(mine.num_owned ? mine.num_owned : 1));
    MPI_Recv(mine.ints, mine.num_ints, MPI_INT, 0, TAG_INTS, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    MPI_Recv(mine.b, mine.num_owned, MPI_DOUBLE, 0, TAG_DOUBLES, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  }

  /* Unpack this rank's lists. */
  const int *items = mine.ints;
  const int *nbr_off = items + mine.num_local;
  const int *nbrs = nbr_off + mine.num_owned + 1;
  const int *parts = nbrs + nbr_off[mine.num_owned];
  const int *send_off = parts + mine.num_neighbours;
  const int *send = send_off + mine.num_neighbours + 1;
  const int *recv_off = send + send_off[mine.num_neighbours];
  const int *recv = recv_off + mine.num_neighbours + 1;
  const int *partner = recv + recv_off[mine.num_neighbours];

  double *u = calloc((size_t)mine.num_local, sizeof(double));
  double *next = malloc(sizeof(double) * (size_t)(mine.num_owned ? mine.num_owned : 1));
  int max_msg = 1;
  for (int j = 0; j < mine.num_neighbours; ++j) {
    int a = send_off[j + 1] - send_off[j], c = recv_off[j + 1] - recv_off[j];
    if (a > max_msg) max_msg = a;
    if (c > max_msg) max_msg = c;
  }
  double *out = malloc(sizeof(double) * (size_t)max_msg), *in = malloc(sizeof(double) * (size_t)max_msg);
  for (int it = 0; it < sweeps; ++it) {
    /* Ghost values, round by round: in each round at most one partner. */
    for (int r = 0; r < mine.num_rounds; ++r) {
      int q = partner[r];
      if (q < 0) continue;
      int j = 0;
      while (j < mine.num_neighbours && parts[j] != q) ++j;
      if (j == mine.num_neighbours) {
        fprintf(stderr, "rank %d: round %d partner %d is not a halo neighbour\n", rank, r, q);
        MPI_Abort(MPI_COMM_WORLD, 1);
      }
      int ns = send_off[j + 1] - send_off[j], nr = recv_off[j + 1] - recv_off[j];
      for (int i = 0; i < ns; ++i) out[i] = u[send[send_off[j] + i]];
      MPI_Sendrecv(out, ns, MPI_DOUBLE, q, TAG_HALO, in, nr, MPI_DOUBLE, q, TAG_HALO, MPI_COMM_WORLD,
                   MPI_STATUS_IGNORE);
      for (int i = 0; i < nr; ++i) u[recv[recv_off[j] + i]] = in[i];
    }
    for (int i = 0; i < mine.num_owned; ++i) {
      double acc = mine.b[i];
      for (int e = nbr_off[i]; e < nbr_off[i + 1]; ++e) acc += u[nbrs[e]];
      next[i] = acc / (double)(nbr_off[i + 1] - nbr_off[i] + 1);
    }
    memcpy(u, next, sizeof(double) * (size_t)mine.num_owned);
  }

  /* Gather the owned values on rank 0 and compare with the serial sweeps. */
  int status = 0;
  if (rank == 0) {
    double *gathered = malloc(sizeof(double) * (size_t)num_triangles);
    for (int i = 0; i < num_triangles; ++i) gathered[i] = NAN;
    for (int i = 0; i < mine.num_owned; ++i) gathered[items[i]] = u[i];
    for (int p = 1; p < size; ++p) {
      int n;
      MPI_Recv(&n, 1, MPI_INT, p, TAG_RESULT, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      int *ids = malloc(sizeof(int) * (size_t)(n ? n : 1));
      double *vals = malloc(sizeof(double) * (size_t)(n ? n : 1));
      MPI_Recv(ids, n, MPI_INT, p, TAG_RESULT, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      MPI_Recv(vals, n, MPI_DOUBLE, p, TAG_RESULT, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      for (int i = 0; i < n; ++i) gathered[ids[i]] = vals[i];
      free(ids);
      free(vals);
    }
    int differ = 0;
    for (int t = 0; t < num_triangles; ++t)
      if (memcmp(&gathered[t], &serial[t], sizeof(double)) != 0) ++differ;
    printf("%d sweeps on %d ranks: %d of %d cells differ from the serial result bit for bit\n", sweeps,
           size, differ, num_triangles);
    status = differ != 0;
    free(gathered);
    free(serial);
  } else {
    MPI_Send(&mine.num_owned, 1, MPI_INT, 0, TAG_RESULT, MPI_COMM_WORLD);
    MPI_Send(items, mine.num_owned, MPI_INT, 0, TAG_RESULT, MPI_COMM_WORLD);
    MPI_Send(u, mine.num_owned, MPI_DOUBLE, 0, TAG_RESULT, MPI_COMM_WORLD);
  }
  MPI_Bcast(&status, 1, MPI_INT, 0, MPI_COMM_WORLD);
  free(out);
  free(in);
  free(u);
  free(next);
  free(mine.ints);
  free(mine.b);
  MPI_Finalize();
  return status;
}
