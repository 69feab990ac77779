"""The reproduction of Nugent & Posch (2000) on top of the spam_analysis library: the job graph,
the runner, the per-group analyses and the report.

    spam-reproduce quick|full|tiny [options]     # or: python3 -m spam_analysis.reproduce ...

Modules: scripts (the example scripts, package data or $SPAM_EXAMPLES, and a Job), jobs (the
job list of each mode, OUT/jobs.json), lammpsrun (the lmp binary, mpirun, what a run's output
says), lmprun (one LAMMPS run with checkpoints), running (reuse, resume, jobs side by side),
analysis2d, analysis3d, analysis_slab, analysis_fig6, droppressure (the groups' numbers),
analysis (all groups together), report (figures, report.md, results.json), cli (the command).

The library (spam_analysis and its modules outside this package) never imports this package;
unittest/python/test_layers.py checks that, and that no import cycle exists.  This file
imports nothing, so that importing one module of the driver does not import all of it.
"""
