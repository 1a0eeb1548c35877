"""report: results in, JSON for programs, rich tables for people, PNG heatmaps and charts out."""
