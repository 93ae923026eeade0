"""Kernels and manifests written by `make derive`, one folder per system. Do not edit by hand."""
