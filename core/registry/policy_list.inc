// Every registered policy, in menu order: one line each, naming the function
// (defined in the policy's own file, beside the policy) that returns its
// PolicyEntry. Adding a policy is its file, one line here and its test
// (docs/CONTRIBUTING.md). Included by registry/policy_registry.cpp only.
HUBLAB_POLICY(random_policy_entry)
HUBLAB_POLICY(random_arms_policy_entry)
HUBLAB_POLICY(naive_policy_entry)
HUBLAB_POLICY(oracle_policy_entry)
HUBLAB_POLICY(myopic_policy_entry)
HUBLAB_POLICY(thompson_policy_entry)
HUBLAB_POLICY(kg_policy_entry)
HUBLAB_POLICY(ids_policy_entry)
HUBLAB_POLICY(ats_policy_entry)
HUBLAB_POLICY(ats_general_policy_entry)
HUBLAB_POLICY(ats_posterior_policy_entry)
HUBLAB_POLICY(estimate_then_plan_policy_entry)
