/* cdef for libwr's track-energy module (libwr/include/wr_energy.h). */
typedef struct wr_energy_config {
    int n_gauss;
    double max_piece;
} wr_energy_config;

void wr_energy_config_init(wr_energy_config *cfg);
int wr_track_energy(const wr_track *track, const wr_energy_config *cfg, size_t nf,
                    const double *omega, size_t nx, const double *xi, double *point,
                    double *rail_w2, double *att_w2, wr_error *err);
