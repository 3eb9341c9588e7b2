! A Fortran code's use of the installed heliograph module (built by the Makefile here).
program consumer
  use mpi
  use heliograph
  implicit none
  type(helio_config_t) :: cfg
  type(helio_renderer_t) :: r
  integer :: ierr, rc
  character(len=*), parameter :: nl = new_line('a')
  call mpi_init(ierr)
  rc = helio_load_config_string(cfg, '[grid]' // nl // 'resolution = [8, 8, 4]' // nl // &
       'extent = [[0.0, 1.0], [0.0, 1.0], [0.0, 0.5]]' // nl // '[render]' // nl // 'enable = false' // nl // &
       'interval = 1' // nl // '[[render.scene]]' // nl // 'field = "N"' // nl, 'consumer.f90')
  if (rc == HELIO_OK) rc = helio_renderer_create(r, cfg, MPI_COMM_WORLD, [helio_box([0, 0, 0], [8, 8, 4])])
  if (rc == HELIO_OK .and. helio_active(r)) rc = -1
  call helio_destroy(r)
  ! A mistake is reported with its key and line.
  call helio_destroy(cfg)
  if (helio_load_config_string(cfg, '[render]' // nl // 'width = -1' // nl, 'bad.toml') /= HELIO_ERROR_CONFIG) rc = -2
  if (index(helio_config_text(cfg), 'bad.toml:2: error: render.width') == 0) rc = -3
  call helio_destroy(cfg)
  if (rc == HELIO_OK) then
    write (*, '(a)') 'consumer.f90: ok'
  else
    write (*, '(a, i0)') 'consumer.f90: FAILED ', rc
  end if
  call mpi_finalize(ierr)
  if (rc /= HELIO_OK) stop 1
end program consumer
