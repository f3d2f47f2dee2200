"""Analysis of result files: it reads what runs wrote and never simulates or trains."""
