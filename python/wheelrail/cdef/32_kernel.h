/* cdef for libwr/include/wr_kernel.h: the moving-wheel kernel table. */
typedef struct wr_kernel_config {
    double speed;
    double step;
    double memory;
    int adjust_step;
    int threads;
    wr_grid_config grid;
    double phase_spacing;
    int builtin_product;
} wr_kernel_config;
void wr_kernel_config_init(wr_kernel_config *cfg);
double wr_kernel_auto_period(double memory);
typedef struct wr_kernel wr_kernel;
wr_kernel *wr_kernel_create(const wr_track *track, const wr_kernel_config *cfg, wr_error *err);
void wr_kernel_destroy(wr_kernel *k);
wr_kernel *wr_kernel_from_table(int phases, int lags, double dt, double step,
                                const double *table, wr_error *err);
void wr_kernel_size(const wr_kernel *k, int *phases, int *lags, double *dt, double *step);
const double *wr_kernel_table(const wr_kernel *k);
double wr_kernel_critical_speed(const wr_kernel *k);
void wr_kernel_get_config(const wr_kernel *k, wr_kernel_config *cfg);
typedef struct wr_kernel_waves wr_kernel_waves;
wr_kernel_waves *wr_kernel_waves_create(const wr_track *track, const wr_kernel_config *cfg,
                                        wr_error *err);
void wr_kernel_waves_destroy(wr_kernel_waves *waves);
size_t wr_kernel_waves_bytes(const wr_kernel_waves *waves);
wr_kernel *wr_kernel_create_with(const wr_track *track, const wr_kernel_waves *waves,
                                 const wr_kernel_config *cfg, wr_error *err);
