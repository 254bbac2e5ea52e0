/* cdef for libwr's time-domain finite stretch (libwr/include/wr_stretch.h). */
#define WR_STRETCH_MAX_WHEELS 8
#define WR_STRETCH_N_QUANTITIES 5
typedef struct wr_stretch_wheel {
    double mass, hertz, load, x0;
} wr_stretch_wheel;
struct wr_vehicle_model;
typedef struct wr_stretch_config {
    wr_finite_config layout;
    double dt, speed, f_max, element, buffer, buffer_damping;
    int lumped, start, n_wheels;
    wr_stretch_wheel wheel[8];
    const struct wr_vehicle_model *vehicle;
} wr_stretch_config;
typedef enum wr_stretch_quantity {
    WR_STRETCH_SPRING0_FORCE = 0, WR_STRETCH_SPRING1_FORCE = 1, WR_STRETCH_RAIL = 2,
    WR_STRETCH_MASS1 = 3, WR_STRETCH_MASS2 = 4
} wr_stretch_quantity;
typedef struct wr_stretch_energy {
    double kinetic, strain, wheel_kinetic, hertz, work;
} wr_stretch_energy;
typedef struct wr_stretch_info {
    size_t n_dof, n_nodes, n_elements, nnz_factor, steps, lost_steps, solves;
    double element, x_min, x_max, wavelength, period_error;
    int n_branches;
} wr_stretch_info;
typedef struct wr_stretch wr_stretch;
void wr_stretch_config_init(wr_stretch_config *cfg);
wr_stretch *wr_stretch_create(const wr_stretch_config *cfg, wr_error *err);
void wr_stretch_destroy(wr_stretch *s);
const char *wr_stretch_errmsg(const wr_stretch *s);
int wr_stretch_step(wr_stretch *s, const double *r, size_t nf, const double *xf,
                    const double *F, double *out);
int wr_stretch_wheel_state(const wr_stretch *s, int i, double out[3]);
int wr_stretch_wheel_load(const wr_stretch *s, int i, double x[4], double weight[4]);
int wr_stretch_run(wr_stretch *s, size_t n, const double *r, double *force, double *rail,
                   double *wheel);
size_t wr_stretch_support_count(const wr_stretch *s);
size_t wr_stretch_support_x(const wr_stretch *s, size_t n, double *x);
int wr_stretch_support_values(const wr_stretch *s, int q, size_t n, double *out);
int wr_stretch_envelope(const wr_stretch *s, int q, size_t n, double *max, double *min);
int wr_stretch_rail(const wr_stretch *s, size_t n, const double *x, double *w);
int wr_stretch_get_energy(const wr_stretch *s, wr_stretch_energy *e);
void wr_stretch_get_info(const wr_stretch *s, wr_stretch_info *info);
