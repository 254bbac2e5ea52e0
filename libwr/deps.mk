# libwr's third-party dependencies: the ONE list of the sources that need them.
# Paths are relative to libwr/src (stage folders, see docs/architecture.md).
# Every other libwr/src/<stage>/*.c is "core" (C99 + libm + POSIX threads) and
# joins the build by wildcard.  Read by the Makefile and by python/build_ffi.py
# (plain `NAME := words` lines only).  A source that starts to call FFTW,
# KLU or BLAS must be added here, else the core-only build (make CORE=1) fails to
# link it (-Wl,--no-undefined).
#
# FFTW 3 (GPL-2.0-or-later): Green's functions, roughness profiles, spectra.
WR_FFTW_SRC := timedomain/green.c excitation/roughness.c spectra/spectra.c
WR_FFTW_LIBS := -lfftw3
WR_FFTW_DEBS := libfftw3-dev
# SuiteSparse KLU (LGPL-2.1-or-later; with BTF, AMD and COLAMD (BSD-3-Clause)
# and SuiteSparse_config): the sparse finite track.  UMFPACK (GPL) is not used.
WR_SUITESPARSE_SRC := finite/finite.c finite/finite_mesh.c finite/finite_sparse.c stretch/stretch.c stretch/stretch_mesh.c stretch/stretch_model.c stretch/stretch_sparse.c stretch/stretch_step.c stretch/stretch_gap.c stretch/stretch_vehicle.c stretch/stretch_nearfield.c stretch/stretch_kink.c
WR_SUITESPARSE_LIBS := -lklu -lamd -lcolamd -lbtf -lsuitesparseconfig
WR_SUITESPARSE_CFLAGS := -I/usr/include/suitesparse
WR_SUITESPARSE_DEBS := libsuitesparse-dev
# BLAS (BLIS, BSD-3-Clause; Debian's serial build): the kernel's matrix
# product, split among libwr's own workers.  BLIS, not OpenBLAS: Debian's
# serial OpenBLAS 0.3.21 is built without USE_LOCKING, so concurrent calls
# from several threads race on its buffers (wrong results, seen here); its
# threaded builds would add a thread pool of their own.  Without BLAS
# (make CORE=1) the kernel uses its built-in product (kernel_product.c):
# the same table to ~1e-15.
WR_BLAS_SRC := timedomain/kernel_product_blas.c
WR_BLAS_LIBS := -lblis
WR_BLAS_CFLAGS := -DWR_HAVE_BLAS
WR_BLAS_DEBS := libblis-serial-dev
# Always needed (also by the core build).
WR_CORE_LIBS := -lpthread -lm
# Vendored (libwr/vendor/, always compiled in, also by the core build):
# tomlc17 (MIT), the TOML parser of the track-file reader; see
# libwr/vendor/tomlc17/README.md for its version and the local patch.  Its
# own flags: the grammar of TOML 1.0, our float conversion, numbers of up
# to 1000 characters, its symbols renamed (tomlc17_names.h).
WR_VENDOR_SRC := tomlc17/tomlc17.c
WR_VENDOR_INC := tomlc17
WR_VENDOR_CFLAGS := -DTOMLC17_TOML_1_0 -DTOMLC17_STRTOD=wr__toml_strtod -DTOMLC17_NUMBER_BUF=1001 -include tomlc17_names.h
