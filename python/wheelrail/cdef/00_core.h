/* cdef for libwr's core API: status codes, track model, periodic solver.
 * Copied from libwr/include/wr.h; enum values are filled by the compiler. */
const char *wr_version(void);

typedef enum wr_status {
    WR_OK = ...,
    WR_INFO_CONTACT_LOST = ...,
    WR_INFO_NEAR_CRITICAL = ...,
    WR_INFO_NOT_PASSIVE = ...,
    WR_INFO_SELF_EXCITED = ...,
    WR_EINVAL = ...,
    WR_ENOMEM = ...,
    WR_ESINGULAR = ...,
    WR_ENOTREADY = ...,
    WR_EINTERNAL = ...,
    WR_EIO = ...
} wr_status;

#define WR_ERRMSG_SIZE ...
typedef struct wr_error {
    int status;
    char message[...];
} wr_error;

const char *wr_strerror(int status);

typedef enum wr_law_type {
    WR_LAW_HYSTERETIC = ...,
    WR_LAW_VISCOUS = ...,
    WR_LAW_PRONY = ...,
    WR_LAW_ZENER = ...
} wr_law_type;

#define WR_LAW_MAX_PARAMS ...
#define WR_LAW_MAX_BRANCHES ...
typedef struct wr_law {
    int type;
    int n_branches;
    double param[...];
    double k_branch[...];
    double tau_branch[...];
    int lossless;
} wr_law;

int wr_law_count(void);
const char *wr_law_name(int type);
int wr_law_lookup(const char *name);
int wr_law_param_count(int type);
const char *wr_law_param_name(int type, int i);
const char *wr_law_param_unit(int type, int i);
int wr_law_column_count(int type);
const char *wr_law_column_name(int type, int j);
const char *wr_law_column_unit(int type, int j);
wr_law wr_law_make_hysteretic(void);
wr_law wr_law_make_viscous(double c);
wr_law wr_law_make_zener(double k_inf, double tau, double alpha);
int wr_law_make_prony(wr_law *law, int n, const double *k, const double *tau);
int wr_law_check(const wr_law *law, double k, const char *where, wr_error *err);
int wr_law_stiffness(const wr_law *law, double k, double eta, double omega, double out[2]);
int wr_law_constant_loss(double k, double eta, double f_lo, double f_hi, double f_ref,
                         wr_law *law, double *k0, double *ripple, wr_error *err);

typedef struct wr_rail {
    double E;
    double G;
    double rho;
    double area;
    double second_moment;
    double kappa;
    double eta;
    wr_law law;
} wr_rail;

typedef enum wr_attachment_kind {
    WR_ATTACH_SPRING = ...,
    WR_ATTACH_OSCILLATOR = ...,
    WR_ATTACH_SLEEPER = ...,
    WR_ATTACH_DAMPER = ...,
    WR_ATTACH_MEASURED = ...
} wr_attachment_kind;

#define WR_ATTACHMENT_MAX_PARAMS ...
#define WR_ATTACHMENT_MAX_SPRINGS ...
typedef struct wr_attachment {
    int kind;
    double x;
    double param[...];
    size_t n_points;
    const double *points;
    wr_law law[...];
} wr_attachment;

int wr_rail_param_count(void);
const char *wr_rail_param_name(int i);
const char *wr_rail_param_unit(int i);
int wr_rail_param_range(int i, double *lo, double *hi);

int wr_attachment_kind_count(void);
const char *wr_attachment_kind_name(int kind);
int wr_attachment_kind_lookup(const char *name);
int wr_attachment_param_count(int kind);
const char *wr_attachment_param_name(int kind, int i);
const char *wr_attachment_param_unit(int kind, int i);
int wr_attachment_param_index(int kind, const char *name);
int wr_attachment_param_range(int kind, int i, double *lo, double *hi, int *lo_inclusive);
int wr_attachment_column_count(int kind);
const char *wr_attachment_column_name(int kind, int j);
const char *wr_attachment_column_unit(int kind, int j);
int wr_attachment_mass_count(int kind);
int wr_attachment_spring_count(int kind);
const char *wr_attachment_spring_name(int kind, int s);
int wr_attachment_spring_index(int kind, const char *name);
int wr_attachment_spring_params(int kind, int s, int *k_index, int *eta_index);
int wr_attachment_check(const wr_attachment *a, const char *where, wr_error *err);
int wr_attachment_stiffness(const wr_attachment *a, double omega, double out[2]);

typedef struct wr_track_config {
    wr_rail rail;
    double bay;
    int n_attachments;
    wr_attachment *attachments;
    int capacity;
} wr_track_config;

typedef enum wr_pad { WR_PAD_STIFF = ..., WR_PAD_SOFT = ... } wr_pad;

void wr_track_config_init(wr_track_config *cfg);
int wr_track_config_paper(wr_track_config *cfg, int pad, double bay, int dampers);
int wr_track_config_add(wr_track_config *cfg, const wr_attachment *a);
int wr_track_config_check(const wr_track_config *cfg, wr_error *err);
int wr_track_config_make_causal(wr_track_config *cfg, double f_lo, double f_hi, double f_ref,
                                wr_error *err);

typedef struct wr_track wr_track;
wr_track *wr_track_create(const wr_track_config *cfg, wr_error *err);
void wr_track_destroy(wr_track *track);
int wr_track_get_config(const wr_track *track, wr_track_config *cfg);
int wr_track_config_copy(wr_track_config *dst, const wr_track_config *src);
void wr_track_config_free(wr_track_config *cfg);
int wr_track_attachment_stiffness(const wr_track *track, int index, double omega, double out[2]);

typedef struct wr_periodic wr_periodic;
wr_periodic *wr_periodic_create(const wr_track *track, wr_error *err);
void wr_periodic_destroy(wr_periodic *p);
const char *wr_periodic_errmsg(const wr_periodic *p);
int wr_periodic_set_omega(wr_periodic *p, double omega);
int wr_periodic_bloch(const wr_periodic *p, double lambda[8]);
int wr_periodic_bloch_log(const wr_periodic *p, double loglam[8]);
int wr_periodic_transfer(const wr_periodic *p, double T[32]);
int wr_periodic_set_source(wr_periodic *p, double xi);
int wr_periodic_eval(wr_periodic *p, size_t n, const double *x, double *w, double *theta);
int wr_periodic_receptance(wr_periodic *p, size_t nf, const double *omega, size_t np,
                           const double *x, const double *xi, double *out, double *theta);

int wr_rail_free_receptance(const wr_rail *rail, double kf, double etaf, double omega,
                            size_t n, const double *dx, double *w, double *theta, wr_error *err);
int wr_row_receptance(const wr_track *track, int n_cells, double omega, double xi, size_t n,
                      const double *x, double *w, wr_error *err);
