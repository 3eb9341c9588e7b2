! A Fortran simulation rendering through the heliograph module: the demo's magnetic-island
! chain (examples/islands.cpp) on this rank's slab of the grid, in the program's own arrays
! with two ghost cells per side (left unfilled here: heliograph reads only active cells and
! fills its own ghost layer), handed to heliograph as they are. The grid comes from the
! TOML's [grid] table, so the same file drives helio-demo and both draw the same frames.
! N, B1 and B3 go over as arrays; B2 is answered by a callback writing into heliograph's own
! buffer, to show both ways.
!
!   mpiexec -n 2 islands_fortran examples/api/islands_3d.toml [steps] [dt] [rebalance]
!
! With `rebalance`, the slab boundaries move by a cell after every render (0 to 3 cells from
! the even split, over and over), as a code that balances its load does, and the program
! tells heliograph (helio_relayout).
module islands_physics
  use, intrinsic :: iso_c_binding
  use heliograph
  implicit none
  real(c_double) :: lo(3), hi(3)
  integer :: res(3)
  ! The chain at the current time (set_time): the demo's constants.
  real(c_double) :: k, b0, eps, shift, y_mid

contains

  ! Cell centre of 0-based global cell c on axis a, as heliograph places it.
  real(c_double) function centre(a, c)
    integer, intent(in) :: a, c
    real(c_double) :: u
    u = (real(c, c_double) + 0.5d0) / real(res(a), c_double)
    if (u <= 0.5d0) then
      centre = lo(a) + (hi(a) - lo(a)) * u
    else
      centre = hi(a) - (hi(a) - lo(a)) * (1.0d0 - u)
    end if
  end function

  subroutine set_time(t)
    real(c_double), intent(in) :: t
    real(c_double) :: lx
    lx = hi(1) - lo(1)
    k = 4.0d0 * acos(-1.0d0) / lx
    b0 = 0.3d0 / (k * k)
    eps = 0.1d0 + (0.7d0 - 0.1d0) * (1.0d0 - exp(-t / (0.5d0 * lx)))
    shift = 0.5d0 * (lo(1) + hi(1)) + 0.25d0 * t
    y_mid = 0.5d0 * (lo(2) + hi(2))
  end subroutine

  ! k x', k y' and d = cosh k y' + eps cos k x' at 0-based global cell (ci, cj).
  subroutine at_cell(ci, cj, kx, ky, d)
    integer, intent(in) :: ci, cj
    real(c_double), intent(out) :: kx, ky, d
    kx = k * (centre(1, ci) - shift)
    ky = k * (centre(2, cj) - y_mid)
    d = cosh(ky) + eps * cos(kx)
  end subroutine

  ! B2 = -d psi / dx on the block heliograph asks for, written into its buffer. (`user` is
  ! what helio_source_set_callbacks was given: nothing here, the state is this module's.)
  function vector_field(user, field, component, view) bind(c) result(ok)
    type(c_ptr), value :: user
    integer(c_int), value :: field, component
    type(helio_view_t), intent(in) :: view
    integer(c_int) :: ok
    real(c_float), pointer :: p(:, :, :)
    real(c_double) :: kx, ky, d
    integer :: i, j, kk
    ok = 0
    if (c_associated(user) .or. field /= HELIO_B .or. component /= 2) return
    p => helio_view_array(view)
    do kk = 1, size(p, 3)
      do j = 1, size(p, 2)
        do i = 1, size(p, 1)
          call at_cell(int(view%lo(1)) + i - 1, int(view%lo(2)) + j - 1, kx, ky, d)
          p(i, j, kk) = real(b0 * k * eps * sin(kx) / d, c_float)
        end do
      end do
    end do
    ok = 1
  end function

end module islands_physics

program islands_fortran
  use mpi
  use heliograph
  use islands_physics
  use, intrinsic :: iso_c_binding, only: c_double, c_funloc, c_null_funptr
  implicit none

  integer, parameter :: ng = 2
  type(helio_config_t) :: cfg
  type(helio_renderer_t) :: r
  type(helio_source_t) :: src
  type(helio_stats_t) :: stats
  real(c_double), allocatable, target :: n(:, :, :), b1(:, :, :), b3(:, :, :)
  real(c_double) :: dt, t
  integer :: dim, ierr, rank, nranks, steps, step, i0, ni, nj, nk, g(3)
  logical :: rebalance
  character(len=256) :: path, arg
  character(:), allocatable :: messages

  call mpi_init(ierr)
  call mpi_comm_rank(MPI_COMM_WORLD, rank, ierr)
  call mpi_comm_size(MPI_COMM_WORLD, nranks, ierr)
  if (command_argument_count() < 1) then
    if (rank == 0) write (*, '(a)') 'usage: islands_fortran CONFIG.toml [steps=2] [dt=2.0] [rebalance]'
    call mpi_finalize(ierr)
    stop 2
  end if
  call get_command_argument(1, path)
  steps = 2
  dt = 2.0d0
  if (command_argument_count() >= 2) then
    call get_command_argument(2, arg)
    read (arg, *) steps
  end if
  if (command_argument_count() >= 3) then
    call get_command_argument(3, arg)
    read (arg, *) dt
  end if
  rebalance = .false.
  if (command_argument_count() >= 4) then
    call get_command_argument(4, arg)
    rebalance = trim(arg) == 'rebalance'
  end if

  ierr = helio_load_config(cfg, trim(path))
  messages = helio_config_text(cfg)
  if (rank == 0) write (*, '(a)', advance='no') messages
  if (ierr == HELIO_OK) ierr = helio_config_grid(cfg, dim, res, lo, hi)
  if (ierr /= HELIO_OK .or. dim < 2) then
    if (rank == 0) write (*, '(a)') 'islands_fortran: cannot use ' // trim(path)
    call helio_destroy(cfg)
    call mpi_finalize(ierr)
    stop 1
  end if

  nj = res(2)
  nk = res(3)
  g = 0
  g(1:dim) = ng
  call take_slab(0)
  ierr = helio_renderer_create(r, cfg, MPI_COMM_WORLD, [helio_box([i0, 0, 0], [ni, nj, nk])], queue_frames=8)
  call helio_destroy(cfg)
  if (ierr /= HELIO_OK) then
    write (*, '(a, i0, a)') 'islands_fortran: rank ', rank, ': ' // helio_renderer_text(r)
    call helio_destroy(r)
    call mpi_finalize(ierr)
    stop 1
  end if
  ierr = helio_source_create(src, r)
  call hand_over()
  ierr = helio_source_set_callbacks(src, c_null_funptr, c_funloc(vector_field))

  do step = 0, steps
    t = step * dt
    if (.not. helio_due(r, step, t)) cycle
    call islands(t)
    ierr = helio_render(r, step, t, src)
    if (ierr /= HELIO_OK) write (*, '(a, i0, a)') 'islands_fortran: step ', step, ': ' // helio_source_text(src)
    if (rebalance) then
      ! The cuts move by a cell, back and forth over 0..3 cells: new arrays for the new
      ! slab, and heliograph is told.
      call take_slab(mod(step + 1, 4))
      ierr = helio_relayout(r, [helio_box([i0, 0, 0], [ni, nj, nk])])
      if (ierr /= HELIO_OK) write (*, '(a)') 'islands_fortran: relayout: ' // helio_renderer_text(r)
      call hand_over()
    end if
  end do
  ierr = helio_finish(r)
  ierr = helio_stats(r, stats)
  if (rank == 0) write (*, '(a, i0, a, i0)') 'islands_fortran: frames=', stats%frames_rendered, &
                                             ' dropped=', stats%frames_dropped
  call helio_destroy(src)
  call helio_destroy(r)
  call mpi_finalize(ierr)

contains

  ! This rank's slab along x1, 0-based global cells i0 .. i0 + ni - 1, the cuts between ranks
  ! moved by `shift` cells, in freshly allocated arrays with their ghost cells.
  subroutine take_slab(shift)
    integer, intent(in) :: shift
    integer :: cut_lo, cut_hi
    cut_lo = res(1) * rank / nranks
    cut_hi = res(1) * (rank + 1) / nranks
    if (rank > 0) cut_lo = cut_lo + shift
    if (rank < nranks - 1) cut_hi = cut_hi + shift
    i0 = cut_lo
    ni = cut_hi - cut_lo
    if (allocated(n)) deallocate (n, b1, b3)
    allocate (n(1 - g(1):ni + g(1), 1 - g(2):nj + g(2), 1 - g(3):nk + g(3)))
    allocate (b1, b3, mold=n)
    n = -1.0d30   ! the ghost cells keep this: heliograph must never read them
    b1 = -1.0d30
    b3 = 0.0d0
  end subroutine

  ! The arrays to heliograph (again after a relayout: the old ones are gone).
  subroutine hand_over()
    integer :: rc
    rc = helio_source_clear(src)
    rc = max(rc, helio_source_add(src, 1, 'N', n, ghost=g))
    rc = max(rc, helio_source_add(src, 1, 'B1', b1, ghost=g))
    rc = max(rc, helio_source_add(src, 1, 'B3', b3, ghost=g))
    if (rc /= HELIO_OK) write (*, '(a)') 'islands_fortran: ' // helio_source_text(src)
  end subroutine

  ! The island chain at time t into the active cells of the arrays.
  subroutine islands(t)
    real(c_double), intent(in) :: t
    real(c_double) :: kx, ky, d
    integer :: i, j, kk
    call set_time(t)
    do kk = 1, nk
      do j = 1, nj
        do i = 1, ni
          call at_cell(i0 + i - 1, j - 1, kx, ky, d)
          n(i, j, kk) = (1.0d0 - eps * eps) / (d * d) + 0.2d0
          b1(i, j, kk) = b0 * k * sinh(ky) / d
        end do
      end do
    end do
  end subroutine

end program islands_fortran
