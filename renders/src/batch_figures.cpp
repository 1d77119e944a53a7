// Batch figures (summary.png).
