"""The paper's claims reproduced through the graph (jobs, claims, claim rules, report) and the runner's comparison of the pairs."""
