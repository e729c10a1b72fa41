"""The report figures (bench/report/plot_figures.py draws them): one module per
figure group over shared helpers and the CSV readers."""
