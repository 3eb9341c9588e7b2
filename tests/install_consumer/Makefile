# A Makefile-built code using the installed heliograph through pkg-config, as codes without
# CMake do (PKG_CONFIG_PATH=<prefix>/lib/pkgconfig).
CC = mpicc
FC = mpifort

all: consumer_c consumer_f

consumer_c: consumer.c
	$(CC) -std=c99 -Wall -o $@ $< $(shell pkg-config --cflags --libs heliograph)

consumer_f: consumer.f90
	$(FC) -Wall -o $@ $< $(shell pkg-config --cflags --libs heliograph-fortran)
