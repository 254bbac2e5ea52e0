/* cdef for libwr's roughness module (libwr/include/wr_roughness.h). */
typedef struct wr_rng {
    uint64_t s[4];
} wr_rng;

void wr_rng_seed(wr_rng *g, uint64_t seed);
uint64_t wr_rng_next(wr_rng *g);
double wr_rng_uniform(wr_rng *g);

typedef struct wr_roughness_config {
    double kr;
    double omega0;
    double n;
    double omega_min;
    double omega_max;
    double d_omega;
    uint64_t seed;
} wr_roughness_config;

void wr_roughness_config_init(wr_roughness_config *cfg);
int wr_roughness_config_check(const wr_roughness_config *cfg, wr_error *err);

#define WR_ROUGHNESS_MAX_COMPONENTS ...

typedef struct wr_roughness wr_roughness;
wr_roughness *wr_roughness_create(const wr_roughness_config *cfg, wr_error *err);
void wr_roughness_destroy(wr_roughness *r);
void wr_roughness_get_config(const wr_roughness *r, wr_roughness_config *cfg);
size_t wr_roughness_count(const wr_roughness *r);
double wr_roughness_period(const wr_roughness *r);
double wr_roughness_rms(const wr_roughness *r);
int wr_roughness_psd(const wr_roughness *r, size_t n, const double *omega, double *S,
                     wr_error *err);
int wr_roughness_psd_integral(const wr_roughness *r, double a, double b, double *out,
                              wr_error *err);
int wr_roughness_components(const wr_roughness *r, size_t first, size_t count,
                            double *omega_c, double *amplitude, double *phase, wr_error *err);
int wr_roughness_eval(const wr_roughness *r, size_t n, const double *x, double *out,
                      wr_error *err);
int wr_roughness_band_range(const wr_roughness *r, int *k_first, int *k_last);
int wr_roughness_band_levels(const wr_roughness *r, int k_first, int k_last, double *centre_m,
                             double *level_db, wr_error *err);
int wr_roughness_sample_stats(size_t n, const double *x, double *mean, double *rms,
                              wr_error *err);
size_t wr_iso3095_limit(size_t cap, int *k, double *lambda_m, double *level_db);

typedef struct wr_roughness_sampler_config {
    double step;
    size_t block;
} wr_roughness_sampler_config;

void wr_roughness_sampler_config_init(wr_roughness_sampler_config *cfg);

typedef struct wr_roughness_sampler wr_roughness_sampler;
wr_roughness_sampler *wr_roughness_sampler_create(const wr_roughness *r, const wr_roughness_sampler_config *cfg,
                              wr_error *err);
void wr_roughness_sampler_destroy(wr_roughness_sampler *p);
const char *wr_roughness_sampler_errmsg(const wr_roughness_sampler *p);
size_t wr_roughness_sampler_max_samples(const wr_roughness_sampler *p);
size_t wr_roughness_sampler_block(const wr_roughness_sampler *p);
size_t wr_roughness_sampler_fft_size(const wr_roughness_sampler *p);
int wr_roughness_sampler_sample(wr_roughness_sampler *p, double x0, size_t n, double *out);
