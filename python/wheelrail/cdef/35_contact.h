/* cdef for libwr/include/wr_contact.h: the moving-wheel contact stepper. */
typedef enum wr_start { WR_START_STATIC = ..., WR_START_REST = ... } wr_start;
typedef struct wr_contact_config {
    double wheel_mass;
    double hertz;
    double load;
    int start;
    int phase0;
} wr_contact_config;
void wr_contact_config_init(wr_contact_config *cfg);
int wr_contact_dt_limit(const wr_kernel *kernel, const wr_contact_config *cfg, double *dt_max,
                        wr_error *err);
int wr_contact_dt_guess(const wr_kernel *kernel, const wr_contact_config *cfg, double *dt_next,
                        wr_error *err);
typedef struct wr_contact wr_contact;
wr_contact *wr_contact_create(const wr_kernel *kernel, const wr_contact_config *cfg,
                              wr_error *err);
void wr_contact_destroy(wr_contact *c);
const char *wr_contact_errmsg(const wr_contact *c);
int wr_contact_step(wr_contact *c, double r, double out[3]);
int wr_contact_run(wr_contact *c, size_t n, const double *r, double *force, double *rail,
                   double *wheel);
size_t wr_contact_steps(const wr_contact *c);
size_t wr_contact_lost_steps(const wr_contact *c);
typedef struct wr_passivity {
    double margin;
    double frequency;
    double relative;
    double band;
} wr_passivity;
static const double WR_PASSIVITY_TOLERANCE;
int wr_contact_flags(const wr_contact *c);
int wr_contact_passivity(const wr_contact *c, wr_passivity *out);
