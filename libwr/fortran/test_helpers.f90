! test_helpers.f90 -- the parts of libwr.f90 that the drift checker cannot
! see (make test-fortran): the Fortran helpers for owning configurations
! (wr_track_config_attachments / _attachment, wr_attachment_points), and
! calls through the new bindings whose argument passing (strings, structs by
! value, output scalars, c_ptr tables) only a run can check.  Each value is
! compared with what the C headers document or with a second C route.
!
! Exact comparisons (==) are meant: copies must come back bit for bit (hence
! -Wno-compare-reals in make test-fortran).
!
! Prints one line per check; stops with status 1 unless every check passes.
program test_helpers
  use, intrinsic :: iso_c_binding
  use libwr
  implicit none

  real(c_double), parameter :: PI = 3.14159265358979323846_c_double
  real(c_double), parameter :: bay = 0.544_c_double
  ! exact in binary, so copies through C must come back bit for bit
  real(c_double), target :: pts(3, 2) = reshape([0.0_c_double, 1e8_c_double, 0.0_c_double, &
                                                 1000.0_c_double, 2e8_c_double, 1e7_c_double], [3, 2])
  type(wr_track_config) :: cfg, soft, got, dst
  type(wr_attachment), pointer :: list(:), list2(:)
  type(wr_attachment) :: a, m
  type(wr_error) :: err
  type(wr_contact_config) :: cc
  type(wr_kernel_config) :: kc
  type(c_ptr) :: track, p, k, src
  real(c_double) :: zs(2)
  real(c_double), pointer :: view(:, :)
  real(c_double) :: v, lo, hi, ks(2), kt(2), lam(8), loglam(8), dt_max, k_h, want, v_cr
  real(c_double), target :: f_cr
  real(c_double) :: table(2) = [1e-9_c_double, 1e-10_c_double]
  integer(c_int) :: st, ipad, incl, n, nm
  character(len=:), allocatable :: name, unit
  integer :: j, n_pass = 0, n_fail = 0
  ! 11. two wheels on a set from tables
  real(c_double), target :: tab2(2) = [1e-9_c_double, 1e-10_c_double], mass(4), force(2), hz(2)
  real(c_double), target :: rr(2, 50), qq(2, 50), r1(50), q1(50)
  real(c_double) :: offs(2) = [0.0_c_double, 0.2_c_double]
  type(c_ptr), target :: tptr(4)
  integer(c_int), target :: wdof(2) = [0_c_int, 1_c_int]
  integer(c_int) :: lf(4) = 0, lg(4) = [2_c_int, 0_c_int, 0_c_int, 2_c_int]
  type(wr_vehicle_config) :: vc
  type(wr_train_config) :: tcf
  type(c_ptr) :: set, tr, c1
  type(wr_law) :: law
  real(c_double) :: k0, ripple, kk(2)

  ! 1. a paper configuration: its C array seen from Fortran
  st = wr_track_config_paper(cfg, WR_PAD_STIFF, bay, 1_c_int)
  call check(st == WR_OK .and. cfg%capacity >= 2, &
             'wr_track_config_paper owns its attachments (capacity >= 2)', real(cfg%capacity, c_double), &
             2.0_c_double)
  list => wr_track_config_attachments(cfg)
  call check(size(list) == 2, 'two attachments (sleeper, damper)', real(size(list), c_double), 2.0_c_double)
  call check(list(1)%kind == WR_ATTACH_SLEEPER .and. list(1)%x == 0.0_c_double, &
             'attachment 1 is the sleeper at x = 0', list(1)%x, 0.0_c_double)
  call check(list(2)%kind == WR_ATTACH_DAMPER .and. list(2)%x == 0.5_c_double * bay, &
             'attachment 2 is the damper at mid-bay', list(2)%x, 0.5_c_double * bay)
  ! param(i + 1) is parameter i: the Fortran index against C's lookup by name
  ipad = wr_attachment_param_index(WR_ATTACH_SLEEPER, wr_cstring('k_pad'))
  st = wr_attachment_get(list(1), wr_cstring('k_pad'), v)
  call check(st == WR_OK .and. v == 300e6_c_double .and. list(1)%param(ipad + 1) == v, &
             'k_pad of the stiff pad, by name and as param(index + 1)', list(1)%param(ipad + 1), &
             300e6_c_double)
  view => wr_attachment_points(list(1))
  call check(size(view) == 0, 'a sleeper has no table (zero-size points)', real(size(view), c_double), &
             0.0_c_double)

  ! 2. a copy of one attachment; indices outside 1 .. n are refused
  a = wr_attachment_make(WR_ATTACH_SPRING, -1.0_c_double)
  st = wr_track_config_attachment(cfg, 2, a)
  call check(st == WR_OK .and. a%kind == list(2)%kind .and. a%x == list(2)%x .and. &
             all(a%param == list(2)%param), 'wr_track_config_attachment(cfg, 2) is attachment 2', &
             a%param(1), list(2)%param(1))
  st = wr_track_config_attachment(cfg, 0, a)
  call check(st == WR_EINVAL, 'index 0 refused (Fortran counts from 1)', real(st, c_double), &
             real(WR_EINVAL, c_double))
  st = wr_track_config_attachment(cfg, 3, a)
  call check(st == WR_EINVAL .and. a%kind == WR_ATTACH_DAMPER, 'index n + 1 refused, a left alone', &
             real(st, c_double), real(WR_EINVAL, c_double))

  ! 3. writing through the pointer changes what C reads: the stiff paper
  ! track with the soft pad written in has the soft paper track's sleeper
  ! stiffness (the same C code on the same numbers: equal to the bit)
  list(1)%param(ipad + 1) = 60e6_c_double
  track = wr_track_create(cfg, err)
  if (.not. c_associated(track)) call die('wr_track_create', err%status, wr_error_message(err))
  st = wr_track_config_paper(soft, WR_PAD_SOFT, bay, 1_c_int)
  if (st /= WR_OK) call die('wr_track_config_paper', st, '')
  list2 => wr_track_config_attachments(soft)
  st = wr_track_attachment_stiffness(track, 0_c_int, 2.0_c_double * PI * 100.0_c_double, kt)
  if (st /= WR_OK) call die('wr_track_attachment_stiffness', st, '')
  st = wr_attachment_stiffness(list2(1), 2.0_c_double * PI * 100.0_c_double, ks)
  if (st /= WR_OK) call die('wr_attachment_stiffness', st, '')
  call check(all(kt == ks), 'k_pad written through the pointer reaches the track', kt(1), ks(1))
  call wr_track_config_free(soft)

  ! 4. wr_track_get_config and wr_track_config_copy give owning deep copies
  st = wr_track_get_config(track, got)
  list2 => wr_track_config_attachments(got)
  call check(st == WR_OK .and. got%capacity > 0 .and. size(list2) == 2 .and. &
             .not. c_associated(got%attachments, cfg%attachments) .and. &
             list2(1)%param(ipad + 1) == 60e6_c_double, &
             'wr_track_get_config: an owning copy with the soft pad', list2(1)%param(ipad + 1), 60e6_c_double)
  call wr_track_config_free(got)
  st = wr_track_config_copy(dst, cfg)
  list2 => wr_track_config_attachments(dst)
  list2(2)%x = 0.1_c_double
  call check(st == WR_OK .and. dst%capacity > 0 .and. list(2)%x == 0.5_c_double * bay, &
             'wr_track_config_copy is deep (changing the copy leaves cfg)', list(2)%x, 0.5_c_double * bay)
  call wr_track_config_free(dst)

  ! 5. a measured attachment: points not copied by the constructor, copied by
  ! wr_track_config_add; K linear in f between rows (wr.h), so at 500 Hz
  ! K = 1.5e8 + 5e6 i to rounding (a few operations: 1e-14)
  m = wr_attachment_measured(0.1_c_double, 2_c_size_t, c_loc(pts))
  st = wr_attachment_check(m, wr_cstring('measured'), err)
  if (st /= WR_OK) call die('wr_attachment_check', st, wr_error_message(err))
  view => wr_attachment_points(m)
  call check(size(view, 1) == 3 .and. size(view, 2) == 2 .and. all(view == pts), &
             'wr_attachment_points gives pts(3, n) back', view(2, 2), pts(2, 2))
  st = wr_track_config_add(cfg, m)
  list => wr_track_config_attachments(cfg)  ! add may move the array: fetch it again
  pts(2, 2) = -1.0_c_double
  view => wr_attachment_points(list(3))
  call check(st == WR_OK .and. size(list) == 3 .and. view(2, 2) == 2e8_c_double, &
             'wr_track_config_add copies the table', view(2, 2), 2e8_c_double)
  st = wr_attachment_stiffness(list(3), 2.0_c_double * PI * 500.0_c_double, ks)
  call check(st == WR_OK .and. abs(ks(1) / 1.5e8_c_double - 1) < 1e-14_c_double .and. &
             abs(ks(2) / 5e6_c_double - 1) < 1e-14_c_double, 'measured K(500 Hz) = 1.5e8 + 5e6i N/m', &
             ks(1), 1.5e8_c_double)

  ! 6. releasing: no attachments left, rail and bay kept
  call wr_track_config_free(cfg)
  list => wr_track_config_attachments(cfg)
  call check(cfg%n_attachments == 0 .and. cfg%capacity == 0 .and. size(list) == 0 .and. cfg%bay == bay, &
             'wr_track_config_free empties cfg, keeps the bay', cfg%bay, bay)

  ! 7. the attachment table through strings (wr.h's table of kinds)
  name = wr_string(wr_attachment_kind_name(WR_ATTACH_MEASURED))
  n = wr_attachment_kind_lookup(wr_cstring('damper'))
  call check(name == 'measured' .and. n == WR_ATTACH_DAMPER, 'kind names: measured <-> 4, damper <-> 3', &
             real(n, c_double), real(WR_ATTACH_DAMPER, c_double))
  n = wr_attachment_param_count(WR_ATTACH_DAMPER)
  name = wr_string(wr_attachment_param_name(WR_ATTACH_DAMPER, 5_c_int))
  unit = wr_string(wr_attachment_param_unit(WR_ATTACH_DAMPER, 5_c_int))
  call check(n == 6 .and. name == 'm2' .and. unit == 'kg', 'damper: 6 parameters, the last m2 in kg', &
             real(n, c_double), 6.0_c_double)
  n = wr_attachment_column_count(WR_ATTACH_MEASURED)
  name = wr_string(wr_attachment_column_name(WR_ATTACH_MEASURED, 0_c_int))
  nm = wr_attachment_mass_count(WR_ATTACH_SPRING)
  call check(n == 3 .and. name == 'freq' .and. nm == 0, &
             'measured: 3 columns from freq; a spring has no mass', &
             real(n, c_double), 3.0_c_double)
  st = wr_attachment_param_range(WR_ATTACH_SLEEPER, 1_c_int, lo, hi, incl)
  call check(st == WR_OK .and. lo == 0.0_c_double .and. hi == 10.0_c_double .and. incl == 1, &
             'eta_pad in [0, 10]', hi, 10.0_c_double)
  a = wr_attachment_make(WR_ATTACH_SPRING, 0.0_c_double)
  st = wr_attachment_set(a, wr_cstring('k'), 1e7_c_double)
  n = wr_attachment_set(a, wr_cstring('m'), 1.0_c_double)
  call check(st == WR_OK .and. a%param(1) == 1e7_c_double .and. n == WR_EINVAL, &
             'wr_attachment_set: k of a spring; m refused', a%param(1), 1e7_c_double)

  ! 7b. damping laws: a zener pad is passive and Hermitian, a bad one
  ! refused; the constant-loss law holds eta = 0.3 within 2 % and its
  ! static stiffness lies below k
  a = wr_attachment_sleeper(0.0_c_double, 3e8_c_double, 0.3_c_double, 131.0_c_double, &
                            4e7_c_double, 0.6_c_double)
  a%law(1) = wr_law_make_zener(9e8_c_double, 1e-3_c_double, 0.4_c_double)
  st = wr_attachment_stiffness(a, 2.0_c_double * PI * 300.0_c_double, kk)
  n = wr_attachment_stiffness(a, -2.0_c_double * PI * 300.0_c_double, ks)
  call check(st == WR_OK .and. n == WR_OK .and. kk(2) > 0 .and. ks(2) == -kk(2) .and. ks(1) == kk(1), &
             'zener pad: Im K > 0 and K(-w) = conj K(w)', kk(2), -ks(2))
  a%law(1)%param(1) = 1e8_c_double
  st = wr_attachment_check(a, wr_cstring('a'), err)
  call check(st == WR_EINVAL .and. index(wr_error_message(err), 'k_inf') > 0, &
             'zener with k_inf < k refused, naming k_inf', real(st, c_double), real(WR_EINVAL, c_double))
  st = wr_law_constant_loss(3e8_c_double, 0.3_c_double, 20.0_c_double, 5000.0_c_double, 0.0_c_double, &
                            law, k0, ripple, err)
  call check(st == WR_OK .and. law%type == WR_LAW_PRONY .and. ripple < 0.02_c_double .and. &
             k0 < 3e8_c_double, 'constant-loss law: prony, ripple < 2 %, k0 < k', ripple, 0.02_c_double)

  ! 8. bloch_log: its exponentials are the Bloch eigenvalues (log/exp of a
  ! few ulps: 1e-12)
  p = wr_periodic_create(track, err)
  if (.not. c_associated(p)) call die('wr_periodic_create', err%status, wr_error_message(err))
  st = wr_periodic_set_omega(p, 2.0_c_double * PI * 563.0_c_double)
  if (st /= WR_OK) call die('wr_periodic_set_omega', st, wr_string(wr_periodic_errmsg(p)))
  st = wr_periodic_bloch(p, lam)
  if (st == WR_OK) st = wr_periodic_bloch_log(p, loglam)
  if (st /= WR_OK) call die('wr_periodic_bloch_log', st, wr_string(wr_periodic_errmsg(p)))
  v = 0.0_c_double
  do j = 1, 7, 2
    v = max(v, abs(exp(cmplx(loglam(j), loglam(j + 1), c_double)) - cmplx(lam(j), lam(j + 1), c_double)) / &
               abs(cmplx(lam(j), lam(j + 1), c_double)))
  end do
  call check(v < 1e-12_c_double .and. loglam(1) < 0 .and. loglam(3) < 0, &
             'exp(wr_periodic_bloch_log) = wr_periodic_bloch', v, 0.0_c_double)
  call wr_periodic_destroy(p)

  ! 9. the kernel's critical speed is the track's; a table kernel has none
  st = wr_track_critical_speed(track, v_cr, c_loc(f_cr), err)
  if (st /= WR_OK) call die('wr_track_critical_speed', st, wr_error_message(err))
  call wr_kernel_config_init(kc)
  kc%memory = 0.01_c_double
  kc%grid%f_max = 5000.0_c_double
  k = wr_kernel_create(track, kc, err)
  if (.not. c_associated(k)) call die('wr_kernel_create', err%status, wr_error_message(err))
  v = wr_kernel_critical_speed(k)
  call check(v == v_cr .and. v_cr > 0 .and. f_cr > 0, 'wr_kernel_critical_speed = wr_track_critical_speed', &
             v, v_cr)
  call wr_kernel_destroy(k)
  k = wr_kernel_from_table(1_c_int, 2_c_int, 1e-4_c_double, 0.002_c_double, table, err)
  if (.not. c_associated(k)) call die('wr_kernel_from_table', err%status, wr_error_message(err))
  v = wr_kernel_critical_speed(k)
  call check(v == 0.0_c_double, 'a kernel from a table: critical speed unknown (0)', v, 0.0_c_double)
  v = wr_kernel_auto_period(0.1_c_double)
  call check(abs(v - 0.15_c_double) < 1e-15_c_double, 'wr_kernel_auto_period(0.1 s) = memory + 0.05 s', &
             v, 0.15_c_double)

  ! 10. the rigid-rail step limit (kernel c_null_ptr) against its formula in
  ! wr_contact.h: 0.8 * 2 sqrt(3) sqrt(M_w / k_H), k_H = 1.5 C_H^(2/3) Q0^(1/3)
  ! (a few roundings apart: 1e-13)
  call wr_contact_config_init(cc)
  st = wr_contact_dt_limit(c_null_ptr, cc, dt_max, err)
  k_h = 1.5_c_double * cc%hertz**(2.0_c_double / 3.0_c_double) * cc%load**(1.0_c_double / 3.0_c_double)
  want = 0.8_c_double * 2.0_c_double * sqrt(3.0_c_double) * sqrt(cc%wheel_mass / k_h)
  call check(st == WR_OK .and. abs(dt_max / want - 1) < 1e-13_c_double, &
             'wr_contact_dt_limit(NULL kernel) = the rigid-rail formula', dt_max, want)
  ! 11. an excitation source (wr_profile.h): a 50 mm sharp flat on a 0.46 m
  ! wheel, sampled twice with add = 1 (sources add): twice the depth at its
  ! centre; the depth is the sagitta R - sqrt(R^2 - L^2/4) (written here with
  ! the cancellation of R - sqrt: good to a few ulps of R, 1e-15)
  src = wr_source_flat_create(0.05_c_double, 0.46_c_double, WR_FLAT_SHARP, 0.0_c_double, &
                              1.0_c_double, err)
  zs = 0
  st = wr_source_sample(src, 1.0_c_double, 2_c_size_t, 0.001_c_double, 1_c_int, zs, err)
  st = ior(st, wr_source_sample(src, 1.0_c_double, 2_c_size_t, 0.001_c_double, 1_c_int, zs, err))
  want = 0.46_c_double - sqrt(0.46_c_double**2 - 0.025_c_double**2)
  n = wr_source_kind_of(src)
  call check(c_associated(src) .and. st == WR_OK .and. abs(zs(1) - 2 * want) < 1e-15_c_double .and. &
             n == WR_SOURCE_FLAT .and. zs(2) < zs(1), &
             'wr_source_sample adds a flat twice: 2 x its depth at its centre', zs(1), 2 * want)
  call wr_source_destroy(src)
  src = wr_source_flat_create(-0.05_c_double, 0.46_c_double, WR_FLAT_SHARP, 0.0_c_double, &
                              0.0_c_double, err)
  call check(.not. c_associated(src) .and. err%status == WR_EINVAL, &
             'wr_source_flat_create refuses a negative length', real(err%status, c_double), &
             real(WR_EINVAL, c_double))
  call wr_kernel_destroy(k)

  ! 11. wr_train.h: two rigid wheels without cross tables run as two single
  ! wheels (the coupled root converges to 1e-14 of A: 1e-10 of the load)
  tptr = [c_loc(tab2), c_null_ptr, c_null_ptr, c_loc(tab2)]
  set = wr_kernel_set_from_tables(2_c_int, offs, 1_c_int, 1e-4_c_double, 0.002_c_double, lf, lg, &
                                  c_loc(tptr), err)
  if (.not. c_associated(set)) call die('wr_kernel_set_from_tables', err%status, wr_error_message(err))
  mass = [800.0_c_double, 0.0_c_double, 0.0_c_double, 800.0_c_double]
  force = [70e3_c_double, 50e3_c_double]
  hz = [118.6e9_c_double, 118.6e9_c_double]
  vc%dofs = 2
  vc%wheels = 2
  vc%mass = c_loc(mass)
  vc%damping = c_null_ptr
  vc%stiffness = c_null_ptr
  vc%force = c_loc(force)
  vc%wheel_dof = c_loc(wdof)
  tcf%hertz = c_loc(hz)
  tcf%start = WR_START_STATIC
  tcf%phase0 = 0
  tr = wr_train_create(set, vc, tcf, err)
  if (.not. c_associated(tr)) call die('wr_train_create', err%status, wr_error_message(err))
  do j = 1, 50
    rr(1, j) = 1e-6_c_double * sin(0.3_c_double * j)
    rr(2, j) = 2e-6_c_double * sin(0.2_c_double * j)
  end do
  st = wr_train_run(tr, 50_c_size_t, c_loc(rr), c_loc(qq), c_null_ptr, c_null_ptr)
  k = wr_kernel_from_table(1_c_int, 2_c_int, 1e-4_c_double, 0.002_c_double, table, err)
  call wr_contact_config_init(cc)
  cc%load = 50e3_c_double
  c1 = wr_contact_create(k, cc, err)
  if (.not. c_associated(c1)) call die('wr_contact_create', err%status, wr_error_message(err))
  r1 = rr(2, :)
  st = ior(st, wr_contact_run(c1, 50_c_size_t, c_loc(r1), c_loc(q1), c_null_ptr, c_null_ptr))
  v = maxval(abs(qq(2, :) - q1)) / 50e3_c_double
  n = wr_train_wheels(tr)
  call check(st == WR_OK .and. n == 2 .and. v < 1e-10_c_double, &
             'wr_train_run: wheel 2 of an uncoupled pair = the single wheel (max |dQ| / Q0)', v, &
             0.0_c_double)
  call wr_contact_destroy(c1)
  call wr_train_destroy(tr)
  call wr_kernel_set_destroy(set)
  call wr_kernel_destroy(k)
  call wr_track_destroy(track)
  deallocate(name, unit)

  print '(i0, a, i0, a)', n_pass, ' passed, ', n_fail, ' failed'
  if (n_fail /= 0) stop 1

contains

  subroutine check(ok, what, got, want)
    logical, intent(in) :: ok
    character(len=*), intent(in) :: what
    real(c_double), intent(in) :: got, want
    character(len=4) :: tag
    tag = merge('ok  ', 'FAIL', ok)
    print '(a, 2x, a, 1x, a, es14.6e3, a, es14.6e3)', tag, what, 'got', got, ', expected', want
    if (ok) then
      n_pass = n_pass + 1
    else
      n_fail = n_fail + 1
    end if
  end subroutine check

  subroutine die(what, status, msg)
    character(len=*), intent(in) :: what, msg
    integer(c_int), intent(in) :: status
    print '(5a)', 'test_helpers: ', what, ': ', wr_string(wr_strerror(status)), ' (' // msg // ')'
    stop 2
  end subroutine die
end program test_helpers
