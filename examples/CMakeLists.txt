# helio-demo and the example configurations arrive with the main-job issue.
