"""The report of a wctgv study, by concern (scripts/report.py is its entry point):

    values, formatting      numbers as the study writes them and as the report shows them
    inputs                  summary.json, results.csv, the contour data
    measures                what the figures and findings share (ke change, classes, noise pairs)
    plotting                the figures' shared style (colours/markers per solver) and helpers
    figures/                one module per figure; figures.RENDER maps names to them
    findings                the key findings' sentences and the definitions
    rendering, outputs      report.md, index.html, summary.json; files written whole
"""
