"""The project's Python code: `reftire.fmu` (driving the FMUs with fmpy and libcosim, the committed
model descriptions, CSV files), `reftire.plot` (the figures' common style), `reftire.comfort`
(ISO 2631-1 ride-comfort metrics), `reftire.system` (co-simulation system files),
`reftire.half_car_system` and `reftire.ride` (the half car on two road tires) and
`reftire.ride_study` (the ride study, local or on a dask cluster). scripts/setup.sh installs it into
.venv in editable mode (pyproject.toml): it reads the model descriptions, FMUs and parameter files
of the checkout it sits in."""
