/* cdef for libwr's finite-track solver (libwr/include/wr_finite.h).
 * Enum values are filled by the compiler. */
typedef enum wr_end_kind {
    WR_END_PERIODIC = ...,
    WR_END_FREE = ...,
    WR_END_PINNED = ...,
    WR_END_CLAMPED = ...
} wr_end_kind;

typedef struct wr_finite_end {
    int kind;
    wr_track_config track;
} wr_finite_end;

typedef struct wr_ballast_gap {
    double x, gap;
} wr_ballast_gap;

typedef struct wr_finite_config {
    wr_rail rail;
    double x_start, x_end;
    size_t n_attachments;
    const wr_attachment *attachments;
    wr_finite_end left, right;
    double max_element;
    size_t max_sources;
    size_t n_gaps;
    const wr_ballast_gap *gaps;
} wr_finite_config;

void wr_finite_config_init(wr_finite_config *cfg);
int wr_finite_config_periodic(wr_finite_config *cfg, const wr_track_config *track,
                              int first_cell, int n_cells, wr_attachment *buf,
                              size_t buf_len, wr_error *err);

int wr_finite_random_spacing(double x_start, double x_end, double spacing, double std,
                             uint64_t seed, size_t cap, double *x, size_t *n, wr_error *err);

typedef struct wr_finite wr_finite;
wr_finite *wr_finite_create(const wr_finite_config *cfg, wr_error *err);
void wr_finite_destroy(wr_finite *f);
const char *wr_finite_errmsg(const wr_finite *f);
int wr_finite_set_omega(wr_finite *f, double omega);
int wr_finite_solve(wr_finite *f, size_t ns, const double *xi, size_t nr, const double *x,
                    double *w, double *theta);
int wr_finite_receptance(wr_finite *f, size_t nf, const double *omega, size_t np,
                         const double *x, const double *xi, double *out, double *theta);
int wr_finite_attachment_response(wr_finite *f, double xi, double *rail, double *mass1,
                                  double *mass2);
size_t wr_finite_attachment_count(const wr_finite *f);
int wr_finite_get_attachment(const wr_finite *f, size_t i, wr_attachment *out);

typedef struct wr_finite_info {
    size_t n_nodes;
    size_t n_dof;
    size_t nnz;
    size_t n_lengths;
    double max_element;
    double min_gap;
    size_t n_factor;
    size_t n_refactor;
    double rcond;
} wr_finite_info;

void wr_finite_get_info(const wr_finite *f, wr_finite_info *info);
size_t wr_finite_get_nodes(const wr_finite *f, size_t n, double *x);
