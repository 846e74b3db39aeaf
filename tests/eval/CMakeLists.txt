# The paper's experiments (section 4.2) on small inputs: scoring, schemas, determinism, errors.
smart_add_test(paper_eval_test paper attention_eval_test.cc preference_eval_test.cc
               popout_eval_test.cc eval_command_test.cc vergence_score_test.cc LIBS smart_eval smart_test_support)
smart_add_test(eval_merge_test paper eval_merge_test.cc LIBS smart_core smart_test_support)
smart_add_test(sweep_test paper sweep_test.cc LIBS smart_eval smart_test_support)
# Moving targets: short pursuit trials that fail beyond issue 27's bars.
smart_add_test(pursuit_test pursuit pursuit_test.cc LIBS smart_eval smart_test_support)
