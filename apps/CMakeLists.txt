# apps/: the `icetank` command line.
