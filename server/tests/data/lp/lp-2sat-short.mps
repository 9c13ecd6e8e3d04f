* dragfleet differential-drag LP (free MPS), SI units
* objective constant (add to the MPS optimum): 1.5707963267948966e0
NAME lp-2sat-short
OBJSENSE
    MIN
ROWS
 N COST
 E dth_2_1
 E dda_2_1
 E dth_2_2
 E dda_2_2
 E dth_2_3
 E dda_2_3
 E dth_2_4
 E dda_2_4
 E dth_2_5
 E dda_2_5
 E dth_2_6
 E dda_2_6
 E dth_2_7
 E dda_2_7
 E dth_2_8
 E dda_2_8
 E dth_2_9
 E dda_2_9
 E dth_2_10
 E dda_2_10
 E dth_2_11
 E dda_2_11
 E dth_2_12
 E dda_2_12
 E dth_2_13
 E dda_2_13
 E dth_2_14
 E dda_2_14
 E dth_2_15
 E dda_2_15
 E dth_2_16
 E dda_2_16
 E dth_2_17
 E dda_2_17
 E dth_2_18
 E dda_2_18
 E dth_2_19
 E dda_2_19
 E dth_2_20
 E dda_2_20
 E dth_2_21
 E dda_2_21
 E dth_2_22
 E dda_2_22
 E dth_2_23
 E dda_2_23
 E dth_2_24
 E dda_2_24
 E dth_2_25
 E dda_2_25
 E dth_2_26
 E dda_2_26
 E dth_2_27
 E dda_2_27
 E dth_2_28
 E dda_2_28
 E dth_2_29
 E dda_2_29
 E dth_2_30
 E dda_2_30
 E dth_2_31
 E dda_2_31
 E dth_2_32
 E dda_2_32
 E dth_2_33
 E dda_2_33
 E dth_2_34
 E dda_2_34
 E dth_2_35
 E dda_2_35
 E dth_2_36
 E dda_2_36
 E dth_2_37
 E dda_2_37
 E dth_2_38
 E dda_2_38
 E dth_2_39
 E dda_2_39
 E dth_2_40
 E dda_2_40
 E dth_2_41
 E dda_2_41
 E dth_2_42
 E dda_2_42
 E dth_2_43
 E dda_2_43
 E dth_2_44
 E dda_2_44
 E dth_2_45
 E dda_2_45
 E dth_2_46
 E dda_2_46
 E dth_2_47
 E dda_2_47
 E dth_2_48
 E dda_2_48
 E dth_2_49
 E dda_2_49
 E dth_2_50
 E dda_2_50
 E dth_2_51
 E dda_2_51
 E dth_2_52
 E dda_2_52
 E dth_2_53
 E dda_2_53
 E dth_2_54
 E dda_2_54
 E dth_2_55
 E dda_2_55
 E dth_2_56
 E dda_2_56
 E dth_2_57
 E dda_2_57
 E dth_2_58
 E dda_2_58
 E dth_2_59
 E dda_2_59
 E dth_2_60
 E dda_2_60
 E dth_2_61
 E dda_2_61
 E dth_2_62
 E dda_2_62
 E dth_2_63
 E dda_2_63
 E dth_2_64
 E dda_2_64
 E dth_2_65
 E dda_2_65
 E dth_2_66
 E dda_2_66
 E dth_2_67
 E dda_2_67
 E dth_2_68
 E dda_2_68
 E dth_2_69
 E dda_2_69
 E dth_2_70
 E dda_2_70
 E dth_2_71
 E dda_2_71
 E dth_2_72
 E dda_2_72
 E dth_2_73
 E dda_2_73
 E dth_2_74
 E dda_2_74
 E dth_2_75
 E dda_2_75
 E dth_2_76
 E dda_2_76
 E dth_2_77
 E dda_2_77
 E dth_2_78
 E dda_2_78
 E dth_2_79
 E dda_2_79
 E dth_2_80
 E dda_2_80
 E dth_2_81
 E dda_2_81
 E dth_2_82
 E dda_2_82
 E dth_2_83
 E dda_2_83
 E dth_2_84
 E dda_2_84
 E dth_2_85
 E dda_2_85
 E dth_2_86
 E dda_2_86
 E dth_2_87
 E dda_2_87
 E dth_2_88
 E dda_2_88
 E dth_2_89
 E dda_2_89
 E dth_2_90
 E dda_2_90
 E dth_2_91
 E dda_2_91
 E dth_2_92
 E dda_2_92
 E dth_2_93
 E dda_2_93
 E dth_2_94
 E dda_2_94
 E dth_2_95
 E dda_2_95
 E dth_2_96
 E dda_2_96
 E dth_2_97
 E dda_2_97
 E dth_2_98
 E dda_2_98
 E dth_2_99
 E dda_2_99
 E dth_2_100
 E dda_2_100
 E dth_2_101
 E dda_2_101
 E dth_2_102
 E dda_2_102
 E dth_2_103
 E dda_2_103
 E dth_2_104
 E dda_2_104
 E dth_2_105
 E dda_2_105
 E dth_2_106
 E dda_2_106
 E dth_2_107
 E dda_2_107
 E dth_2_108
 E dda_2_108
 E dth_2_109
 E dda_2_109
 E dth_2_110
 E dda_2_110
 E dth_2_111
 E dda_2_111
 E dth_2_112
 E dda_2_112
 E dth_2_113
 E dda_2_113
 E dth_2_114
 E dda_2_114
 E dth_2_115
 E dda_2_115
 E dth_2_116
 E dda_2_116
 E dth_2_117
 E dda_2_117
 E dth_2_118
 E dda_2_118
 E dth_2_119
 E dda_2_119
 E dth_2_120
 E dda_2_120
 E dth_2_121
 E dda_2_121
 E dth_2_122
 E dda_2_122
 E dth_2_123
 E dda_2_123
 E dth_2_124
 E dda_2_124
 E dth_2_125
 E dda_2_125
 E dth_2_126
 E dda_2_126
 E dth_2_127
 E dda_2_127
 E dth_2_128
 E dda_2_128
 E dth_2_129
 E dda_2_129
 E dth_2_130
 E dda_2_130
 E dth_2_131
 E dda_2_131
 E dth_2_132
 E dda_2_132
 E dth_2_133
 E dda_2_133
 E dth_2_134
 E dda_2_134
 E dth_2_135
 E dda_2_135
 E dth_2_136
 E dda_2_136
 E dth_2_137
 E dda_2_137
 E dth_2_138
 E dda_2_138
 E dth_2_139
 E dda_2_139
 E dth_2_140
 E dda_2_140
 E dth_2_141
 E dda_2_141
 E dth_2_142
 E dda_2_142
 E dth_2_143
 E dda_2_143
 E dth_2_144
 E dda_2_144
 E dth_2_145
 E dda_2_145
 E dth_2_146
 E dda_2_146
 E dth_2_147
 E dda_2_147
 E dth_2_148
 E dda_2_148
 E dth_2_149
 E dda_2_149
 E dth_2_150
 E dda_2_150
 E dth_2_151
 E dda_2_151
 E dth_2_152
 E dda_2_152
 E dth_2_153
 E dda_2_153
 E dth_2_154
 E dda_2_154
 E dth_2_155
 E dda_2_155
 E dth_2_156
 E dda_2_156
 E dth_2_157
 E dda_2_157
 E dth_2_158
 E dda_2_158
 E dth_2_159
 E dda_2_159
 E dth_2_160
 E dda_2_160
 E dth_2_161
 E dda_2_161
 E dth_2_162
 E dda_2_162
 E dth_2_163
 E dda_2_163
 E dth_2_164
 E dda_2_164
 E dth_2_165
 E dda_2_165
 E dth_2_166
 E dda_2_166
 E dth_2_167
 E dda_2_167
 E dth_2_168
 E dda_2_168
 E dth_2_169
 E dda_2_169
 E dth_2_170
 E dda_2_170
 E dth_2_171
 E dda_2_171
 E dth_2_172
 E dda_2_172
 E dth_2_173
 E dda_2_173
 E dth_2_174
 E dda_2_174
 E dth_2_175
 E dda_2_175
 E dth_2_176
 E dda_2_176
 E dth_2_177
 E dda_2_177
 E dth_2_178
 E dda_2_178
 E dth_2_179
 E dda_2_179
 E dth_2_180
 E dda_2_180
 E dth_2_181
 E dda_2_181
 E dth_2_182
 E dda_2_182
 E dth_2_183
 E dda_2_183
 E dth_2_184
 E dda_2_184
 E dth_2_185
 E dda_2_185
 E dth_2_186
 E dda_2_186
 E dth_2_187
 E dda_2_187
 E dth_2_188
 E dda_2_188
 E dth_2_189
 E dda_2_189
 E dth_2_190
 E dda_2_190
 E dth_2_191
 E dda_2_191
 E dth_2_192
 E dda_2_192
 E dth_2_193
 E dda_2_193
 E dth_2_194
 E dda_2_194
 E dth_2_195
 E dda_2_195
 E dth_2_196
 E dda_2_196
 E dth_2_197
 E dda_2_197
 E dth_2_198
 E dda_2_198
 E dth_2_199
 E dda_2_199
 E dth_2_200
 E dda_2_200
 E dth_2_201
 E dda_2_201
 E dth_2_202
 E dda_2_202
 E dth_2_203
 E dda_2_203
 E dth_2_204
 E dda_2_204
 E dth_2_205
 E dda_2_205
 E dth_2_206
 E dda_2_206
 E dth_2_207
 E dda_2_207
 E dth_2_208
 E dda_2_208
 E dth_2_209
 E dda_2_209
 E dth_2_210
 E dda_2_210
 E dth_2_211
 E dda_2_211
 E dth_2_212
 E dda_2_212
 E dth_2_213
 E dda_2_213
 E dth_2_214
 E dda_2_214
 E dth_2_215
 E dda_2_215
 E dth_2_216
 E dda_2_216
 E dth_2_217
 E dda_2_217
 E dth_2_218
 E dda_2_218
 E dth_2_219
 E dda_2_219
 E dth_2_220
 E dda_2_220
 E dth_2_221
 E dda_2_221
 E dth_2_222
 E dda_2_222
 E dth_2_223
 E dda_2_223
 E dth_2_224
 E dda_2_224
 E dth_2_225
 E dda_2_225
 E dth_2_226
 E dda_2_226
 E dth_2_227
 E dda_2_227
 E dth_2_228
 E dda_2_228
 E dth_2_229
 E dda_2_229
 E dth_2_230
 E dda_2_230
 E dth_2_231
 E dda_2_231
 E dth_2_232
 E dda_2_232
 E dth_2_233
 E dda_2_233
 E dth_2_234
 E dda_2_234
 E dth_2_235
 E dda_2_235
 E dth_2_236
 E dda_2_236
 E dth_2_237
 E dda_2_237
 E dth_2_238
 E dda_2_238
 E dth_2_239
 E dda_2_239
 E dth_2_240
 E dda_2_240
 E dth_2_241
 E dda_2_241
 E dth_2_242
 E dda_2_242
 E dth_2_243
 E dda_2_243
 E dth_2_244
 E dda_2_244
 E dth_2_245
 E dda_2_245
 E dth_2_246
 E dda_2_246
 E dth_2_247
 E dda_2_247
 E dth_2_248
 E dda_2_248
 E dth_2_249
 E dda_2_249
 E dth_2_250
 E dda_2_250
 E dth_2_251
 E dda_2_251
 E dth_2_252
 E dda_2_252
 E dth_2_253
 E dda_2_253
 E dth_2_254
 E dda_2_254
 E dth_2_255
 E dda_2_255
 E dth_2_256
 E dda_2_256
 E dth_2_257
 E dda_2_257
 E dth_2_258
 E dda_2_258
 E dth_2_259
 E dda_2_259
 E dth_2_260
 E dda_2_260
 E dth_2_261
 E dda_2_261
 E dth_2_262
 E dda_2_262
 E dth_2_263
 E dda_2_263
 E dth_2_264
 E dda_2_264
 E dth_2_265
 E dda_2_265
 E dth_2_266
 E dda_2_266
 E dth_2_267
 E dda_2_267
 E dth_2_268
 E dda_2_268
 E dth_2_269
 E dda_2_269
 E dth_2_270
 E dda_2_270
 E dth_2_271
 E dda_2_271
 E dth_2_272
 E dda_2_272
 E dth_2_273
 E dda_2_273
 E dth_2_274
 E dda_2_274
 E dth_2_275
 E dda_2_275
 E dth_2_276
 E dda_2_276
 E dth_2_277
 E dda_2_277
 E dth_2_278
 E dda_2_278
 E dth_2_279
 E dda_2_279
 E dth_2_280
 E dda_2_280
 E dth_2_281
 E dda_2_281
 E dth_2_282
 E dda_2_282
 E dth_2_283
 E dda_2_283
 E dth_2_284
 E dda_2_284
 E dth_2_285
 E dda_2_285
 E dth_2_286
 E dda_2_286
 E dth_2_287
 E dda_2_287
 E dth_2_288
 E dda_2_288
 E dth_2_289
 E dda_2_289
 E dth_2_290
 E dda_2_290
 E dth_2_291
 E dda_2_291
 E dth_2_292
 E dda_2_292
 E dth_2_293
 E dda_2_293
 E dth_2_294
 E dda_2_294
 E dth_2_295
 E dda_2_295
 E dth_2_296
 E dda_2_296
 E dth_2_297
 E dda_2_297
 E dth_2_298
 E dda_2_298
 E dth_2_299
 E dda_2_299
 E dth_2_300
 E dda_2_300
 E dth_2_301
 E dda_2_301
 E dth_2_302
 E dda_2_302
 E dth_2_303
 E dda_2_303
 E dth_2_304
 E dda_2_304
 E dth_2_305
 E dda_2_305
 E dth_2_306
 E dda_2_306
 E dth_2_307
 E dda_2_307
 E dth_2_308
 E dda_2_308
 E dth_2_309
 E dda_2_309
 E dth_2_310
 E dda_2_310
 E dth_2_311
 E dda_2_311
 E dth_2_312
 E dda_2_312
 E dth_2_313
 E dda_2_313
 E dth_2_314
 E dda_2_314
 E dth_2_315
 E dda_2_315
 E dth_2_316
 E dda_2_316
 E dth_2_317
 E dda_2_317
 E dth_2_318
 E dda_2_318
 E dth_2_319
 E dda_2_319
 E dth_2_320
 E dda_2_320
 E dth_2_321
 E dda_2_321
 E dth_2_322
 E dda_2_322
 E dth_2_323
 E dda_2_323
 E dth_2_324
 E dda_2_324
 E dth_2_325
 E dda_2_325
 E dth_2_326
 E dda_2_326
 E dth_2_327
 E dda_2_327
 E dth_2_328
 E dda_2_328
 E dth_2_329
 E dda_2_329
 E dth_2_330
 E dda_2_330
 E dth_2_331
 E dda_2_331
 E dth_2_332
 E dda_2_332
 E dth_2_333
 E dda_2_333
 E dth_2_334
 E dda_2_334
 E dth_2_335
 E dda_2_335
 E dth_2_336
 E dda_2_336
 E dth_2_337
 E dda_2_337
 E dth_2_338
 E dda_2_338
 E dth_2_339
 E dda_2_339
 E dth_2_340
 E dda_2_340
 E dth_2_341
 E dda_2_341
 E dth_2_342
 E dda_2_342
 E dth_2_343
 E dda_2_343
 E dth_2_344
 E dda_2_344
 E dth_2_345
 E dda_2_345
 E dth_2_346
 E dda_2_346
 E dth_2_347
 E dda_2_347
 E dth_2_348
 E dda_2_348
 E dth_2_349
 E dda_2_349
 E dth_2_350
 E dda_2_350
 E dth_2_351
 E dda_2_351
 E dth_2_352
 E dda_2_352
 E dth_2_353
 E dda_2_353
 E dth_2_354
 E dda_2_354
 E dth_2_355
 E dda_2_355
 E dth_2_356
 E dda_2_356
 E dth_2_357
 E dda_2_357
 E dth_2_358
 E dda_2_358
 E dth_2_359
 E dda_2_359
 E dth_2_360
 E dda_2_360
 E dth_2_361
 E dda_2_361
 E dth_2_362
 E dda_2_362
 E dth_2_363
 E dda_2_363
 E dth_2_364
 E dda_2_364
 E dth_2_365
 E dda_2_365
 E dth_2_366
 E dda_2_366
 E dth_2_367
 E dda_2_367
 E dth_2_368
 E dda_2_368
 E dth_2_369
 E dda_2_369
 E dth_2_370
 E dda_2_370
 E dth_2_371
 E dda_2_371
 E dth_2_372
 E dda_2_372
 E dth_2_373
 E dda_2_373
 E dth_2_374
 E dda_2_374
 E dth_2_375
 E dda_2_375
 E dth_2_376
 E dda_2_376
 E dth_2_377
 E dda_2_377
 E dth_2_378
 E dda_2_378
 E dth_2_379
 E dda_2_379
 E dth_2_380
 E dda_2_380
 E dth_2_381
 E dda_2_381
 E dth_2_382
 E dda_2_382
 E dth_2_383
 E dda_2_383
 E dth_2_384
 E dda_2_384
 E dth_2_385
 E dda_2_385
 E dth_2_386
 E dda_2_386
 E dth_2_387
 E dda_2_387
 E dth_2_388
 E dda_2_388
 E dth_2_389
 E dda_2_389
 E dth_2_390
 E dda_2_390
 E dth_2_391
 E dda_2_391
 E dth_2_392
 E dda_2_392
 E dth_2_393
 E dda_2_393
 E dth_2_394
 E dda_2_394
 E dth_2_395
 E dda_2_395
 E dth_2_396
 E dda_2_396
 E dth_2_397
 E dda_2_397
 E dth_2_398
 E dda_2_398
 E dth_2_399
 E dda_2_399
 E dth_2_400
 E dda_2_400
 E dth_2_401
 E dda_2_401
 E dth_2_402
 E dda_2_402
 E dth_2_403
 E dda_2_403
 E dth_2_404
 E dda_2_404
 E dth_2_405
 E dda_2_405
 E dth_2_406
 E dda_2_406
 E dth_2_407
 E dda_2_407
 E dth_2_408
 E dda_2_408
 E dth_2_409
 E dda_2_409
 E dth_2_410
 E dda_2_410
 E dth_2_411
 E dda_2_411
 E dth_2_412
 E dda_2_412
 E dth_2_413
 E dda_2_413
 E dth_2_414
 E dda_2_414
 E dth_2_415
 E dda_2_415
 E dth_2_416
 E dda_2_416
 E dth_2_417
 E dda_2_417
 E dth_2_418
 E dda_2_418
 E dth_2_419
 E dda_2_419
 E dth_2_420
 E dda_2_420
 E dth_2_421
 E dda_2_421
 E dth_2_422
 E dda_2_422
 E dth_2_423
 E dda_2_423
 E dth_2_424
 E dda_2_424
 E dth_2_425
 E dda_2_425
 E dth_2_426
 E dda_2_426
 E dth_2_427
 E dda_2_427
 E dth_2_428
 E dda_2_428
 E dth_2_429
 E dda_2_429
 E dth_2_430
 E dda_2_430
 E dth_2_431
 E dda_2_431
 E dth_2_432
 E dda_2_432
 E dth_2_433
 E dda_2_433
 E dth_2_434
 E dda_2_434
 E dth_2_435
 E dda_2_435
 E dth_2_436
 E dda_2_436
 E dth_2_437
 E dda_2_437
 E dth_2_438
 E dda_2_438
 E dth_2_439
 E dda_2_439
 E dth_2_440
 E dda_2_440
 E dth_2_441
 E dda_2_441
 E dth_2_442
 E dda_2_442
 E dth_2_443
 E dda_2_443
 E dth_2_444
 E dda_2_444
 E dth_2_445
 E dda_2_445
 E dth_2_446
 E dda_2_446
 E dth_2_447
 E dda_2_447
 E dth_2_448
 E dda_2_448
 E dth_2_449
 E dda_2_449
 E dth_2_450
 E dda_2_450
 E dth_2_451
 E dda_2_451
 E dth_2_452
 E dda_2_452
 E dth_2_453
 E dda_2_453
 E dth_2_454
 E dda_2_454
 E dth_2_455
 E dda_2_455
 E dth_2_456
 E dda_2_456
 E dth_2_457
 E dda_2_457
 E dth_2_458
 E dda_2_458
 E dth_2_459
 E dda_2_459
 L absp_2_2
 L absm_2_2
 L absp_2_3
 L absm_2_3
 L absp_2_4
 L absm_2_4
 L absp_2_5
 L absm_2_5
 L absp_2_6
 L absm_2_6
 L absp_2_7
 L absm_2_7
 L absp_2_8
 L absm_2_8
 L absp_2_9
 L absm_2_9
 L absp_2_10
 L absm_2_10
 L absp_2_11
 L absm_2_11
 L absp_2_12
 L absm_2_12
 L absp_2_13
 L absm_2_13
 L absp_2_14
 L absm_2_14
 L absp_2_15
 L absm_2_15
 L absp_2_16
 L absm_2_16
 L absp_2_17
 L absm_2_17
 L absp_2_18
 L absm_2_18
 L absp_2_19
 L absm_2_19
 L absp_2_20
 L absm_2_20
 L absp_2_21
 L absm_2_21
 L absp_2_22
 L absm_2_22
 L absp_2_23
 L absm_2_23
 L absp_2_24
 L absm_2_24
 L absp_2_25
 L absm_2_25
 L absp_2_26
 L absm_2_26
 L absp_2_27
 L absm_2_27
 L absp_2_28
 L absm_2_28
 L absp_2_29
 L absm_2_29
 L absp_2_30
 L absm_2_30
 L absp_2_31
 L absm_2_31
 L absp_2_32
 L absm_2_32
 L absp_2_33
 L absm_2_33
 L absp_2_34
 L absm_2_34
 L absp_2_35
 L absm_2_35
 L absp_2_36
 L absm_2_36
 L absp_2_37
 L absm_2_37
 L absp_2_38
 L absm_2_38
 L absp_2_39
 L absm_2_39
 L absp_2_40
 L absm_2_40
 L absp_2_41
 L absm_2_41
 L absp_2_42
 L absm_2_42
 L absp_2_43
 L absm_2_43
 L absp_2_44
 L absm_2_44
 L absp_2_45
 L absm_2_45
 L absp_2_46
 L absm_2_46
 L absp_2_47
 L absm_2_47
 L absp_2_48
 L absm_2_48
 L absp_2_49
 L absm_2_49
 L absp_2_50
 L absm_2_50
 L absp_2_51
 L absm_2_51
 L absp_2_52
 L absm_2_52
 L absp_2_53
 L absm_2_53
 L absp_2_54
 L absm_2_54
 L absp_2_55
 L absm_2_55
 L absp_2_56
 L absm_2_56
 L absp_2_57
 L absm_2_57
 L absp_2_58
 L absm_2_58
 L absp_2_59
 L absm_2_59
 L absp_2_60
 L absm_2_60
 L absp_2_61
 L absm_2_61
 L absp_2_62
 L absm_2_62
 L absp_2_63
 L absm_2_63
 L absp_2_64
 L absm_2_64
 L absp_2_65
 L absm_2_65
 L absp_2_66
 L absm_2_66
 L absp_2_67
 L absm_2_67
 L absp_2_68
 L absm_2_68
 L absp_2_69
 L absm_2_69
 L absp_2_70
 L absm_2_70
 L absp_2_71
 L absm_2_71
 L absp_2_72
 L absm_2_72
 L absp_2_73
 L absm_2_73
 L absp_2_74
 L absm_2_74
 L absp_2_75
 L absm_2_75
 L absp_2_76
 L absm_2_76
 L absp_2_77
 L absm_2_77
 L absp_2_78
 L absm_2_78
 L absp_2_79
 L absm_2_79
 L absp_2_80
 L absm_2_80
 L absp_2_81
 L absm_2_81
 L absp_2_82
 L absm_2_82
 L absp_2_83
 L absm_2_83
 L absp_2_84
 L absm_2_84
 L absp_2_85
 L absm_2_85
 L absp_2_86
 L absm_2_86
 L absp_2_87
 L absm_2_87
 L absp_2_88
 L absm_2_88
 L absp_2_89
 L absm_2_89
 L absp_2_90
 L absm_2_90
 L absp_2_91
 L absm_2_91
 L absp_2_92
 L absm_2_92
 L absp_2_93
 L absm_2_93
 L absp_2_94
 L absm_2_94
 L absp_2_95
 L absm_2_95
 L absp_2_96
 L absm_2_96
 L absp_2_97
 L absm_2_97
 L absp_2_98
 L absm_2_98
 L absp_2_99
 L absm_2_99
 L absp_2_100
 L absm_2_100
 L absp_2_101
 L absm_2_101
 L absp_2_102
 L absm_2_102
 L absp_2_103
 L absm_2_103
 L absp_2_104
 L absm_2_104
 L absp_2_105
 L absm_2_105
 L absp_2_106
 L absm_2_106
 L absp_2_107
 L absm_2_107
 L absp_2_108
 L absm_2_108
 L absp_2_109
 L absm_2_109
 L absp_2_110
 L absm_2_110
 L absp_2_111
 L absm_2_111
 L absp_2_112
 L absm_2_112
 L absp_2_113
 L absm_2_113
 L absp_2_114
 L absm_2_114
 L absp_2_115
 L absm_2_115
 L absp_2_116
 L absm_2_116
 L absp_2_117
 L absm_2_117
 L absp_2_118
 L absm_2_118
 L absp_2_119
 L absm_2_119
 L absp_2_120
 L absm_2_120
 L absp_2_121
 L absm_2_121
 L absp_2_122
 L absm_2_122
 L absp_2_123
 L absm_2_123
 L absp_2_124
 L absm_2_124
 L absp_2_125
 L absm_2_125
 L absp_2_126
 L absm_2_126
 L absp_2_127
 L absm_2_127
 L absp_2_128
 L absm_2_128
 L absp_2_129
 L absm_2_129
 L absp_2_130
 L absm_2_130
 L absp_2_131
 L absm_2_131
 L absp_2_132
 L absm_2_132
 L absp_2_133
 L absm_2_133
 L absp_2_134
 L absm_2_134
 L absp_2_135
 L absm_2_135
 L absp_2_136
 L absm_2_136
 L absp_2_137
 L absm_2_137
 L absp_2_138
 L absm_2_138
 L absp_2_139
 L absm_2_139
 L absp_2_140
 L absm_2_140
 L absp_2_141
 L absm_2_141
 L absp_2_142
 L absm_2_142
 L absp_2_143
 L absm_2_143
 L absp_2_144
 L absm_2_144
 L absp_2_145
 L absm_2_145
 L absp_2_146
 L absm_2_146
 L absp_2_147
 L absm_2_147
 L absp_2_148
 L absm_2_148
 L absp_2_149
 L absm_2_149
 L absp_2_150
 L absm_2_150
 L absp_2_151
 L absm_2_151
 L absp_2_152
 L absm_2_152
 L absp_2_153
 L absm_2_153
 L absp_2_154
 L absm_2_154
 L absp_2_155
 L absm_2_155
 L absp_2_156
 L absm_2_156
 L absp_2_157
 L absm_2_157
 L absp_2_158
 L absm_2_158
 L absp_2_159
 L absm_2_159
 L absp_2_160
 L absm_2_160
 L absp_2_161
 L absm_2_161
 L absp_2_162
 L absm_2_162
 L absp_2_163
 L absm_2_163
 L absp_2_164
 L absm_2_164
 L absp_2_165
 L absm_2_165
 L absp_2_166
 L absm_2_166
 L absp_2_167
 L absm_2_167
 L absp_2_168
 L absm_2_168
 L absp_2_169
 L absm_2_169
 L absp_2_170
 L absm_2_170
 L absp_2_171
 L absm_2_171
 L absp_2_172
 L absm_2_172
 L absp_2_173
 L absm_2_173
 L absp_2_174
 L absm_2_174
 L absp_2_175
 L absm_2_175
 L absp_2_176
 L absm_2_176
 L absp_2_177
 L absm_2_177
 L absp_2_178
 L absm_2_178
 L absp_2_179
 L absm_2_179
 L absp_2_180
 L absm_2_180
 L absp_2_181
 L absm_2_181
 L absp_2_182
 L absm_2_182
 L absp_2_183
 L absm_2_183
 L absp_2_184
 L absm_2_184
 L absp_2_185
 L absm_2_185
 L absp_2_186
 L absm_2_186
 L absp_2_187
 L absm_2_187
 L absp_2_188
 L absm_2_188
 L absp_2_189
 L absm_2_189
 L absp_2_190
 L absm_2_190
 L absp_2_191
 L absm_2_191
 L absp_2_192
 L absm_2_192
 L absp_2_193
 L absm_2_193
 L absp_2_194
 L absm_2_194
 L absp_2_195
 L absm_2_195
 L absp_2_196
 L absm_2_196
 L absp_2_197
 L absm_2_197
 L absp_2_198
 L absm_2_198
 L absp_2_199
 L absm_2_199
 L absp_2_200
 L absm_2_200
 L absp_2_201
 L absm_2_201
 L absp_2_202
 L absm_2_202
 L absp_2_203
 L absm_2_203
 L absp_2_204
 L absm_2_204
 L absp_2_205
 L absm_2_205
 L absp_2_206
 L absm_2_206
 L absp_2_207
 L absm_2_207
 L absp_2_208
 L absm_2_208
 L absp_2_209
 L absm_2_209
 L absp_2_210
 L absm_2_210
 L absp_2_211
 L absm_2_211
 L absp_2_212
 L absm_2_212
 L absp_2_213
 L absm_2_213
 L absp_2_214
 L absm_2_214
 L absp_2_215
 L absm_2_215
 L absp_2_216
 L absm_2_216
 L absp_2_217
 L absm_2_217
 L absp_2_218
 L absm_2_218
 L absp_2_219
 L absm_2_219
 L absp_2_220
 L absm_2_220
 L absp_2_221
 L absm_2_221
 L absp_2_222
 L absm_2_222
 L absp_2_223
 L absm_2_223
 L absp_2_224
 L absm_2_224
 L absp_2_225
 L absm_2_225
 L absp_2_226
 L absm_2_226
 L absp_2_227
 L absm_2_227
 L absp_2_228
 L absm_2_228
 L absp_2_229
 L absm_2_229
 L absp_2_230
 L absm_2_230
 L absp_2_231
 L absm_2_231
 L absp_2_232
 L absm_2_232
 L absp_2_233
 L absm_2_233
 L absp_2_234
 L absm_2_234
 L absp_2_235
 L absm_2_235
 L absp_2_236
 L absm_2_236
 L absp_2_237
 L absm_2_237
 L absp_2_238
 L absm_2_238
 L absp_2_239
 L absm_2_239
 L absp_2_240
 L absm_2_240
 L absp_2_241
 L absm_2_241
 L absp_2_242
 L absm_2_242
 L absp_2_243
 L absm_2_243
 L absp_2_244
 L absm_2_244
 L absp_2_245
 L absm_2_245
 L absp_2_246
 L absm_2_246
 L absp_2_247
 L absm_2_247
 L absp_2_248
 L absm_2_248
 L absp_2_249
 L absm_2_249
 L absp_2_250
 L absm_2_250
 L absp_2_251
 L absm_2_251
 L absp_2_252
 L absm_2_252
 L absp_2_253
 L absm_2_253
 L absp_2_254
 L absm_2_254
 L absp_2_255
 L absm_2_255
 L absp_2_256
 L absm_2_256
 L absp_2_257
 L absm_2_257
 L absp_2_258
 L absm_2_258
 L absp_2_259
 L absm_2_259
 L absp_2_260
 L absm_2_260
 L absp_2_261
 L absm_2_261
 L absp_2_262
 L absm_2_262
 L absp_2_263
 L absm_2_263
 L absp_2_264
 L absm_2_264
 L absp_2_265
 L absm_2_265
 L absp_2_266
 L absm_2_266
 L absp_2_267
 L absm_2_267
 L absp_2_268
 L absm_2_268
 L absp_2_269
 L absm_2_269
 L absp_2_270
 L absm_2_270
 L absp_2_271
 L absm_2_271
 L absp_2_272
 L absm_2_272
 L absp_2_273
 L absm_2_273
 L absp_2_274
 L absm_2_274
 L absp_2_275
 L absm_2_275
 L absp_2_276
 L absm_2_276
 L absp_2_277
 L absm_2_277
 L absp_2_278
 L absm_2_278
 L absp_2_279
 L absm_2_279
 L absp_2_280
 L absm_2_280
 L absp_2_281
 L absm_2_281
 L absp_2_282
 L absm_2_282
 L absp_2_283
 L absm_2_283
 L absp_2_284
 L absm_2_284
 L absp_2_285
 L absm_2_285
 L absp_2_286
 L absm_2_286
 L absp_2_287
 L absm_2_287
 L absp_2_288
 L absm_2_288
 L absp_2_289
 L absm_2_289
 L absp_2_290
 L absm_2_290
 L absp_2_291
 L absm_2_291
 L absp_2_292
 L absm_2_292
 L absp_2_293
 L absm_2_293
 L absp_2_294
 L absm_2_294
 L absp_2_295
 L absm_2_295
 L absp_2_296
 L absm_2_296
 L absp_2_297
 L absm_2_297
 L absp_2_298
 L absm_2_298
 L absp_2_299
 L absm_2_299
 L absp_2_300
 L absm_2_300
 L absp_2_301
 L absm_2_301
 L absp_2_302
 L absm_2_302
 L absp_2_303
 L absm_2_303
 L absp_2_304
 L absm_2_304
 L absp_2_305
 L absm_2_305
 L absp_2_306
 L absm_2_306
 L absp_2_307
 L absm_2_307
 L absp_2_308
 L absm_2_308
 L absp_2_309
 L absm_2_309
 L absp_2_310
 L absm_2_310
 L absp_2_311
 L absm_2_311
 L absp_2_312
 L absm_2_312
 L absp_2_313
 L absm_2_313
 L absp_2_314
 L absm_2_314
 L absp_2_315
 L absm_2_315
 L absp_2_316
 L absm_2_316
 L absp_2_317
 L absm_2_317
 L absp_2_318
 L absm_2_318
 L absp_2_319
 L absm_2_319
 L absp_2_320
 L absm_2_320
 L absp_2_321
 L absm_2_321
 L absp_2_322
 L absm_2_322
 L absp_2_323
 L absm_2_323
 L absp_2_324
 L absm_2_324
 L absp_2_325
 L absm_2_325
 L absp_2_326
 L absm_2_326
 L absp_2_327
 L absm_2_327
 L absp_2_328
 L absm_2_328
 L absp_2_329
 L absm_2_329
 L absp_2_330
 L absm_2_330
 L absp_2_331
 L absm_2_331
 L absp_2_332
 L absm_2_332
 L absp_2_333
 L absm_2_333
 L absp_2_334
 L absm_2_334
 L absp_2_335
 L absm_2_335
 L absp_2_336
 L absm_2_336
 L absp_2_337
 L absm_2_337
 L absp_2_338
 L absm_2_338
 L absp_2_339
 L absm_2_339
 L absp_2_340
 L absm_2_340
 L absp_2_341
 L absm_2_341
 L absp_2_342
 L absm_2_342
 L absp_2_343
 L absm_2_343
 L absp_2_344
 L absm_2_344
 L absp_2_345
 L absm_2_345
 L absp_2_346
 L absm_2_346
 L absp_2_347
 L absm_2_347
 L absp_2_348
 L absm_2_348
 L absp_2_349
 L absm_2_349
 L absp_2_350
 L absm_2_350
 L absp_2_351
 L absm_2_351
 L absp_2_352
 L absm_2_352
 L absp_2_353
 L absm_2_353
 L absp_2_354
 L absm_2_354
 L absp_2_355
 L absm_2_355
 L absp_2_356
 L absm_2_356
 L absp_2_357
 L absm_2_357
 L absp_2_358
 L absm_2_358
 L absp_2_359
 L absm_2_359
 L absp_2_360
 L absm_2_360
 L absp_2_361
 L absm_2_361
 L absp_2_362
 L absm_2_362
 L absp_2_363
 L absm_2_363
 L absp_2_364
 L absm_2_364
 L absp_2_365
 L absm_2_365
 L absp_2_366
 L absm_2_366
 L absp_2_367
 L absm_2_367
 L absp_2_368
 L absm_2_368
 L absp_2_369
 L absm_2_369
 L absp_2_370
 L absm_2_370
 L absp_2_371
 L absm_2_371
 L absp_2_372
 L absm_2_372
 L absp_2_373
 L absm_2_373
 L absp_2_374
 L absm_2_374
 L absp_2_375
 L absm_2_375
 L absp_2_376
 L absm_2_376
 L absp_2_377
 L absm_2_377
 L absp_2_378
 L absm_2_378
 L absp_2_379
 L absm_2_379
 L absp_2_380
 L absm_2_380
 L absp_2_381
 L absm_2_381
 L absp_2_382
 L absm_2_382
 L absp_2_383
 L absm_2_383
 L absp_2_384
 L absm_2_384
 L absp_2_385
 L absm_2_385
 L absp_2_386
 L absm_2_386
 L absp_2_387
 L absm_2_387
 L absp_2_388
 L absm_2_388
 L absp_2_389
 L absm_2_389
 L absp_2_390
 L absm_2_390
 L absp_2_391
 L absm_2_391
 L absp_2_392
 L absm_2_392
 L absp_2_393
 L absm_2_393
 L absp_2_394
 L absm_2_394
 L absp_2_395
 L absm_2_395
 L absp_2_396
 L absm_2_396
 L absp_2_397
 L absm_2_397
 L absp_2_398
 L absm_2_398
 L absp_2_399
 L absm_2_399
 L absp_2_400
 L absm_2_400
 L absp_2_401
 L absm_2_401
 L absp_2_402
 L absm_2_402
 L absp_2_403
 L absm_2_403
 L absp_2_404
 L absm_2_404
 L absp_2_405
 L absm_2_405
 L absp_2_406
 L absm_2_406
 L absp_2_407
 L absm_2_407
 L absp_2_408
 L absm_2_408
 L absp_2_409
 L absm_2_409
 L absp_2_410
 L absm_2_410
 L absp_2_411
 L absm_2_411
 L absp_2_412
 L absm_2_412
 L absp_2_413
 L absm_2_413
 L absp_2_414
 L absm_2_414
 L absp_2_415
 L absm_2_415
 L absp_2_416
 L absm_2_416
 L absp_2_417
 L absm_2_417
 L absp_2_418
 L absm_2_418
 L absp_2_419
 L absm_2_419
 L absp_2_420
 L absm_2_420
 L absp_2_421
 L absm_2_421
 L absp_2_422
 L absm_2_422
 L absp_2_423
 L absm_2_423
 L absp_2_424
 L absm_2_424
 L absp_2_425
 L absm_2_425
 L absp_2_426
 L absm_2_426
 L absp_2_427
 L absm_2_427
 L absp_2_428
 L absm_2_428
 L absp_2_429
 L absm_2_429
 L absp_2_430
 L absm_2_430
 L absp_2_431
 L absm_2_431
 L absp_2_432
 L absm_2_432
 L absp_2_433
 L absm_2_433
 L absp_2_434
 L absm_2_434
 L absp_2_435
 L absm_2_435
 L absp_2_436
 L absm_2_436
 L absp_2_437
 L absm_2_437
 L absp_2_438
 L absm_2_438
 L absp_2_439
 L absm_2_439
 L absp_2_440
 L absm_2_440
 L absp_2_441
 L absm_2_441
 L absp_2_442
 L absm_2_442
 L absp_2_443
 L absm_2_443
 L absp_2_444
 L absm_2_444
 L absp_2_445
 L absm_2_445
 L absp_2_446
 L absm_2_446
 L absp_2_447
 L absm_2_447
 L absp_2_448
 L absm_2_448
 L absp_2_449
 L absm_2_449
 L absp_2_450
 L absm_2_450
 L absp_2_451
 L absm_2_451
 L absp_2_452
 L absm_2_452
 L absp_2_453
 L absm_2_453
 L absp_2_454
 L absm_2_454
 L absp_2_455
 L absm_2_455
 L absp_2_456
 L absm_2_456
 L absp_2_457
 L absm_2_457
 L absp_2_458
 L absm_2_458
 L absp_2_459
 L absm_2_459
 L absp_2_460
 L absm_2_460
COLUMNS
 u_1_1 COST 1e0
 u_1_1 dth_2_1 4.1756906423784735e-5
 u_1_1 dda_2_1 -6.041613073085129e1
 u_1_2 COST 1e0
 u_1_2 dth_2_2 4.1756906423784735e-5
 u_1_2 dda_2_2 -6.041613073085129e1
 u_1_3 COST 1e0
 u_1_3 dth_2_3 4.1756906423784735e-5
 u_1_3 dda_2_3 -6.041613073085129e1
 u_1_4 COST 1e0
 u_1_4 dth_2_4 4.1756906423784735e-5
 u_1_4 dda_2_4 -6.041613073085129e1
 u_1_5 COST 1e0
 u_1_5 dth_2_5 4.1756906423784735e-5
 u_1_5 dda_2_5 -6.041613073085129e1
 u_1_6 COST 1e0
 u_1_6 dth_2_6 4.1756906423784735e-5
 u_1_6 dda_2_6 -6.041613073085129e1
 u_1_7 COST 1e0
 u_1_7 dth_2_7 4.1756906423784735e-5
 u_1_7 dda_2_7 -6.041613073085129e1
 u_1_8 COST 1e0
 u_1_8 dth_2_8 4.1756906423784735e-5
 u_1_8 dda_2_8 -6.041613073085129e1
 u_1_9 COST 1e0
 u_1_9 dth_2_9 4.1756906423784735e-5
 u_1_9 dda_2_9 -6.041613073085129e1
 u_1_10 COST 1e0
 u_1_10 dth_2_10 4.1756906423784735e-5
 u_1_10 dda_2_10 -6.041613073085129e1
 u_1_11 COST 1e0
 u_1_11 dth_2_11 4.1756906423784735e-5
 u_1_11 dda_2_11 -6.041613073085129e1
 u_1_12 COST 1e0
 u_1_12 dth_2_12 4.1756906423784735e-5
 u_1_12 dda_2_12 -6.041613073085129e1
 u_1_13 COST 1e0
 u_1_13 dth_2_13 4.1756906423784735e-5
 u_1_13 dda_2_13 -6.041613073085129e1
 u_1_14 COST 1e0
 u_1_14 dth_2_14 4.1756906423784735e-5
 u_1_14 dda_2_14 -6.041613073085129e1
 u_1_15 COST 1e0
 u_1_15 dth_2_15 4.1756906423784735e-5
 u_1_15 dda_2_15 -6.041613073085129e1
 u_1_16 COST 1e0
 u_1_16 dth_2_16 4.1756906423784735e-5
 u_1_16 dda_2_16 -6.041613073085129e1
 u_1_17 COST 1e0
 u_1_17 dth_2_17 4.1756906423784735e-5
 u_1_17 dda_2_17 -6.041613073085129e1
 u_1_18 COST 1e0
 u_1_18 dth_2_18 4.1756906423784735e-5
 u_1_18 dda_2_18 -6.041613073085129e1
 u_1_19 COST 1e0
 u_1_19 dth_2_19 4.1756906423784735e-5
 u_1_19 dda_2_19 -6.041613073085129e1
 u_1_20 COST 1e0
 u_1_20 dth_2_20 4.1756906423784735e-5
 u_1_20 dda_2_20 -6.041613073085129e1
 u_1_21 COST 1e0
 u_1_21 dth_2_21 4.1756906423784735e-5
 u_1_21 dda_2_21 -6.041613073085129e1
 u_1_22 COST 1e0
 u_1_22 dth_2_22 4.1756906423784735e-5
 u_1_22 dda_2_22 -6.041613073085129e1
 u_1_23 COST 1e0
 u_1_23 dth_2_23 4.1756906423784735e-5
 u_1_23 dda_2_23 -6.041613073085129e1
 u_1_24 COST 1e0
 u_1_24 dth_2_24 4.1756906423784735e-5
 u_1_24 dda_2_24 -6.041613073085129e1
 u_1_25 COST 1e0
 u_1_25 dth_2_25 4.1756906423784735e-5
 u_1_25 dda_2_25 -6.041613073085129e1
 u_1_26 COST 1e0
 u_1_26 dth_2_26 4.1756906423784735e-5
 u_1_26 dda_2_26 -6.041613073085129e1
 u_1_27 COST 1e0
 u_1_27 dth_2_27 4.1756906423784735e-5
 u_1_27 dda_2_27 -6.041613073085129e1
 u_1_28 COST 1e0
 u_1_28 dth_2_28 4.1756906423784735e-5
 u_1_28 dda_2_28 -6.041613073085129e1
 u_1_29 COST 1e0
 u_1_29 dth_2_29 4.1756906423784735e-5
 u_1_29 dda_2_29 -6.041613073085129e1
 u_1_30 COST 1e0
 u_1_30 dth_2_30 4.1756906423784735e-5
 u_1_30 dda_2_30 -6.041613073085129e1
 u_1_31 COST 1e0
 u_1_31 dth_2_31 4.1756906423784735e-5
 u_1_31 dda_2_31 -6.041613073085129e1
 u_1_32 COST 1e0
 u_1_32 dth_2_32 4.1756906423784735e-5
 u_1_32 dda_2_32 -6.041613073085129e1
 u_1_33 COST 1e0
 u_1_33 dth_2_33 4.1756906423784735e-5
 u_1_33 dda_2_33 -6.041613073085129e1
 u_1_34 COST 1e0
 u_1_34 dth_2_34 4.1756906423784735e-5
 u_1_34 dda_2_34 -6.041613073085129e1
 u_1_35 COST 1e0
 u_1_35 dth_2_35 4.1756906423784735e-5
 u_1_35 dda_2_35 -6.041613073085129e1
 u_1_36 COST 1e0
 u_1_36 dth_2_36 4.1756906423784735e-5
 u_1_36 dda_2_36 -6.041613073085129e1
 u_1_37 COST 1e0
 u_1_37 dth_2_37 4.1756906423784735e-5
 u_1_37 dda_2_37 -6.041613073085129e1
 u_1_38 COST 1e0
 u_1_38 dth_2_38 4.1756906423784735e-5
 u_1_38 dda_2_38 -6.041613073085129e1
 u_1_39 COST 1e0
 u_1_39 dth_2_39 4.1756906423784735e-5
 u_1_39 dda_2_39 -6.041613073085129e1
 u_1_40 COST 1e0
 u_1_40 dth_2_40 4.1756906423784735e-5
 u_1_40 dda_2_40 -6.041613073085129e1
 u_1_41 COST 1e0
 u_1_41 dth_2_41 4.1756906423784735e-5
 u_1_41 dda_2_41 -6.041613073085129e1
 u_1_42 COST 1e0
 u_1_42 dth_2_42 4.1756906423784735e-5
 u_1_42 dda_2_42 -6.041613073085129e1
 u_1_43 COST 1e0
 u_1_43 dth_2_43 4.1756906423784735e-5
 u_1_43 dda_2_43 -6.041613073085129e1
 u_1_44 COST 1e0
 u_1_44 dth_2_44 4.1756906423784735e-5
 u_1_44 dda_2_44 -6.041613073085129e1
 u_1_45 COST 1e0
 u_1_45 dth_2_45 4.1756906423784735e-5
 u_1_45 dda_2_45 -6.041613073085129e1
 u_1_46 COST 1e0
 u_1_46 dth_2_46 4.1756906423784735e-5
 u_1_46 dda_2_46 -6.041613073085129e1
 u_1_47 COST 1e0
 u_1_47 dth_2_47 4.1756906423784735e-5
 u_1_47 dda_2_47 -6.041613073085129e1
 u_1_48 COST 1e0
 u_1_48 dth_2_48 4.1756906423784735e-5
 u_1_48 dda_2_48 -6.041613073085129e1
 u_1_49 COST 1e0
 u_1_49 dth_2_49 4.1756906423784735e-5
 u_1_49 dda_2_49 -6.041613073085129e1
 u_1_50 COST 1e0
 u_1_50 dth_2_50 4.1756906423784735e-5
 u_1_50 dda_2_50 -6.041613073085129e1
 u_1_51 COST 1e0
 u_1_51 dth_2_51 4.1756906423784735e-5
 u_1_51 dda_2_51 -6.041613073085129e1
 u_1_52 COST 1e0
 u_1_52 dth_2_52 4.1756906423784735e-5
 u_1_52 dda_2_52 -6.041613073085129e1
 u_1_53 COST 1e0
 u_1_53 dth_2_53 4.1756906423784735e-5
 u_1_53 dda_2_53 -6.041613073085129e1
 u_1_54 COST 1e0
 u_1_54 dth_2_54 4.1756906423784735e-5
 u_1_54 dda_2_54 -6.041613073085129e1
 u_1_55 COST 1e0
 u_1_55 dth_2_55 4.1756906423784735e-5
 u_1_55 dda_2_55 -6.041613073085129e1
 u_1_56 COST 1e0
 u_1_56 dth_2_56 4.1756906423784735e-5
 u_1_56 dda_2_56 -6.041613073085129e1
 u_1_57 COST 1e0
 u_1_57 dth_2_57 4.1756906423784735e-5
 u_1_57 dda_2_57 -6.041613073085129e1
 u_1_58 COST 1e0
 u_1_58 dth_2_58 4.1756906423784735e-5
 u_1_58 dda_2_58 -6.041613073085129e1
 u_1_59 COST 1e0
 u_1_59 dth_2_59 4.1756906423784735e-5
 u_1_59 dda_2_59 -6.041613073085129e1
 u_1_60 COST 1e0
 u_1_60 dth_2_60 4.1756906423784735e-5
 u_1_60 dda_2_60 -6.041613073085129e1
 u_1_61 COST 1e0
 u_1_61 dth_2_61 4.1756906423784735e-5
 u_1_61 dda_2_61 -6.041613073085129e1
 u_1_62 COST 1e0
 u_1_62 dth_2_62 4.1756906423784735e-5
 u_1_62 dda_2_62 -6.041613073085129e1
 u_1_63 COST 1e0
 u_1_63 dth_2_63 4.1756906423784735e-5
 u_1_63 dda_2_63 -6.041613073085129e1
 u_1_64 COST 1e0
 u_1_64 dth_2_64 4.1756906423784735e-5
 u_1_64 dda_2_64 -6.041613073085129e1
 u_1_65 COST 1e0
 u_1_65 dth_2_65 4.1756906423784735e-5
 u_1_65 dda_2_65 -6.041613073085129e1
 u_1_66 COST 1e0
 u_1_66 dth_2_66 4.1756906423784735e-5
 u_1_66 dda_2_66 -6.041613073085129e1
 u_1_67 COST 1e0
 u_1_67 dth_2_67 4.1756906423784735e-5
 u_1_67 dda_2_67 -6.041613073085129e1
 u_1_68 COST 1e0
 u_1_68 dth_2_68 4.1756906423784735e-5
 u_1_68 dda_2_68 -6.041613073085129e1
 u_1_69 COST 1e0
 u_1_69 dth_2_69 4.1756906423784735e-5
 u_1_69 dda_2_69 -6.041613073085129e1
 u_1_70 COST 1e0
 u_1_70 dth_2_70 4.1756906423784735e-5
 u_1_70 dda_2_70 -6.041613073085129e1
 u_1_71 COST 1e0
 u_1_71 dth_2_71 4.1756906423784735e-5
 u_1_71 dda_2_71 -6.041613073085129e1
 u_1_72 COST 1e0
 u_1_72 dth_2_72 4.1756906423784735e-5
 u_1_72 dda_2_72 -6.041613073085129e1
 u_1_73 COST 1e0
 u_1_73 dth_2_73 4.1756906423784735e-5
 u_1_73 dda_2_73 -6.041613073085129e1
 u_1_74 COST 1e0
 u_1_74 dth_2_74 4.1756906423784735e-5
 u_1_74 dda_2_74 -6.041613073085129e1
 u_1_75 COST 1e0
 u_1_75 dth_2_75 4.1756906423784735e-5
 u_1_75 dda_2_75 -6.041613073085129e1
 u_1_76 COST 1e0
 u_1_76 dth_2_76 4.1756906423784735e-5
 u_1_76 dda_2_76 -6.041613073085129e1
 u_1_77 COST 1e0
 u_1_77 dth_2_77 4.1756906423784735e-5
 u_1_77 dda_2_77 -6.041613073085129e1
 u_1_78 COST 1e0
 u_1_78 dth_2_78 4.1756906423784735e-5
 u_1_78 dda_2_78 -6.041613073085129e1
 u_1_79 COST 1e0
 u_1_79 dth_2_79 4.1756906423784735e-5
 u_1_79 dda_2_79 -6.041613073085129e1
 u_1_80 COST 1e0
 u_1_80 dth_2_80 4.1756906423784735e-5
 u_1_80 dda_2_80 -6.041613073085129e1
 u_1_81 COST 1e0
 u_1_81 dth_2_81 4.1756906423784735e-5
 u_1_81 dda_2_81 -6.041613073085129e1
 u_1_82 COST 1e0
 u_1_82 dth_2_82 4.1756906423784735e-5
 u_1_82 dda_2_82 -6.041613073085129e1
 u_1_83 COST 1e0
 u_1_83 dth_2_83 4.1756906423784735e-5
 u_1_83 dda_2_83 -6.041613073085129e1
 u_1_84 COST 1e0
 u_1_84 dth_2_84 4.1756906423784735e-5
 u_1_84 dda_2_84 -6.041613073085129e1
 u_1_85 COST 1e0
 u_1_85 dth_2_85 4.1756906423784735e-5
 u_1_85 dda_2_85 -6.041613073085129e1
 u_1_86 COST 1e0
 u_1_86 dth_2_86 4.1756906423784735e-5
 u_1_86 dda_2_86 -6.041613073085129e1
 u_1_87 COST 1e0
 u_1_87 dth_2_87 4.1756906423784735e-5
 u_1_87 dda_2_87 -6.041613073085129e1
 u_1_88 COST 1e0
 u_1_88 dth_2_88 4.1756906423784735e-5
 u_1_88 dda_2_88 -6.041613073085129e1
 u_1_89 COST 1e0
 u_1_89 dth_2_89 4.1756906423784735e-5
 u_1_89 dda_2_89 -6.041613073085129e1
 u_1_90 COST 1e0
 u_1_90 dth_2_90 4.1756906423784735e-5
 u_1_90 dda_2_90 -6.041613073085129e1
 u_1_91 COST 1e0
 u_1_91 dth_2_91 4.1756906423784735e-5
 u_1_91 dda_2_91 -6.041613073085129e1
 u_1_92 COST 1e0
 u_1_92 dth_2_92 4.1756906423784735e-5
 u_1_92 dda_2_92 -6.041613073085129e1
 u_1_93 COST 1e0
 u_1_93 dth_2_93 4.1756906423784735e-5
 u_1_93 dda_2_93 -6.041613073085129e1
 u_1_94 COST 1e0
 u_1_94 dth_2_94 4.1756906423784735e-5
 u_1_94 dda_2_94 -6.041613073085129e1
 u_1_95 COST 1e0
 u_1_95 dth_2_95 4.1756906423784735e-5
 u_1_95 dda_2_95 -6.041613073085129e1
 u_1_96 COST 1e0
 u_1_96 dth_2_96 4.1756906423784735e-5
 u_1_96 dda_2_96 -6.041613073085129e1
 u_1_97 COST 1e0
 u_1_97 dth_2_97 4.1756906423784735e-5
 u_1_97 dda_2_97 -6.041613073085129e1
 u_1_98 COST 1e0
 u_1_98 dth_2_98 4.1756906423784735e-5
 u_1_98 dda_2_98 -6.041613073085129e1
 u_1_99 COST 1e0
 u_1_99 dth_2_99 4.1756906423784735e-5
 u_1_99 dda_2_99 -6.041613073085129e1
 u_1_100 COST 1e0
 u_1_100 dth_2_100 4.1756906423784735e-5
 u_1_100 dda_2_100 -6.041613073085129e1
 u_1_101 COST 1e0
 u_1_101 dth_2_101 4.1756906423784735e-5
 u_1_101 dda_2_101 -6.041613073085129e1
 u_1_102 COST 1e0
 u_1_102 dth_2_102 4.1756906423784735e-5
 u_1_102 dda_2_102 -6.041613073085129e1
 u_1_103 COST 1e0
 u_1_103 dth_2_103 4.1756906423784735e-5
 u_1_103 dda_2_103 -6.041613073085129e1
 u_1_104 COST 1e0
 u_1_104 dth_2_104 4.1756906423784735e-5
 u_1_104 dda_2_104 -6.041613073085129e1
 u_1_105 COST 1e0
 u_1_105 dth_2_105 4.1756906423784735e-5
 u_1_105 dda_2_105 -6.041613073085129e1
 u_1_106 COST 1e0
 u_1_106 dth_2_106 4.1756906423784735e-5
 u_1_106 dda_2_106 -6.041613073085129e1
 u_1_107 COST 1e0
 u_1_107 dth_2_107 4.1756906423784735e-5
 u_1_107 dda_2_107 -6.041613073085129e1
 u_1_108 COST 1e0
 u_1_108 dth_2_108 4.1756906423784735e-5
 u_1_108 dda_2_108 -6.041613073085129e1
 u_1_109 COST 1e0
 u_1_109 dth_2_109 4.1756906423784735e-5
 u_1_109 dda_2_109 -6.041613073085129e1
 u_1_110 COST 1e0
 u_1_110 dth_2_110 4.1756906423784735e-5
 u_1_110 dda_2_110 -6.041613073085129e1
 u_1_111 COST 1e0
 u_1_111 dth_2_111 4.1756906423784735e-5
 u_1_111 dda_2_111 -6.041613073085129e1
 u_1_112 COST 1e0
 u_1_112 dth_2_112 4.1756906423784735e-5
 u_1_112 dda_2_112 -6.041613073085129e1
 u_1_113 COST 1e0
 u_1_113 dth_2_113 4.1756906423784735e-5
 u_1_113 dda_2_113 -6.041613073085129e1
 u_1_114 COST 1e0
 u_1_114 dth_2_114 4.1756906423784735e-5
 u_1_114 dda_2_114 -6.041613073085129e1
 u_1_115 COST 1e0
 u_1_115 dth_2_115 4.1756906423784735e-5
 u_1_115 dda_2_115 -6.041613073085129e1
 u_1_116 COST 1e0
 u_1_116 dth_2_116 4.1756906423784735e-5
 u_1_116 dda_2_116 -6.041613073085129e1
 u_1_117 COST 1e0
 u_1_117 dth_2_117 4.1756906423784735e-5
 u_1_117 dda_2_117 -6.041613073085129e1
 u_1_118 COST 1e0
 u_1_118 dth_2_118 4.1756906423784735e-5
 u_1_118 dda_2_118 -6.041613073085129e1
 u_1_119 COST 1e0
 u_1_119 dth_2_119 4.1756906423784735e-5
 u_1_119 dda_2_119 -6.041613073085129e1
 u_1_120 COST 1e0
 u_1_120 dth_2_120 4.1756906423784735e-5
 u_1_120 dda_2_120 -6.041613073085129e1
 u_1_121 COST 1e0
 u_1_121 dth_2_121 4.1756906423784735e-5
 u_1_121 dda_2_121 -6.041613073085129e1
 u_1_122 COST 1e0
 u_1_122 dth_2_122 4.1756906423784735e-5
 u_1_122 dda_2_122 -6.041613073085129e1
 u_1_123 COST 1e0
 u_1_123 dth_2_123 4.1756906423784735e-5
 u_1_123 dda_2_123 -6.041613073085129e1
 u_1_124 COST 1e0
 u_1_124 dth_2_124 4.1756906423784735e-5
 u_1_124 dda_2_124 -6.041613073085129e1
 u_1_125 COST 1e0
 u_1_125 dth_2_125 4.1756906423784735e-5
 u_1_125 dda_2_125 -6.041613073085129e1
 u_1_126 COST 1e0
 u_1_126 dth_2_126 4.1756906423784735e-5
 u_1_126 dda_2_126 -6.041613073085129e1
 u_1_127 COST 1e0
 u_1_127 dth_2_127 4.1756906423784735e-5
 u_1_127 dda_2_127 -6.041613073085129e1
 u_1_128 COST 1e0
 u_1_128 dth_2_128 4.1756906423784735e-5
 u_1_128 dda_2_128 -6.041613073085129e1
 u_1_129 COST 1e0
 u_1_129 dth_2_129 4.1756906423784735e-5
 u_1_129 dda_2_129 -6.041613073085129e1
 u_1_130 COST 1e0
 u_1_130 dth_2_130 4.1756906423784735e-5
 u_1_130 dda_2_130 -6.041613073085129e1
 u_1_131 COST 1e0
 u_1_131 dth_2_131 4.1756906423784735e-5
 u_1_131 dda_2_131 -6.041613073085129e1
 u_1_132 COST 1e0
 u_1_132 dth_2_132 4.1756906423784735e-5
 u_1_132 dda_2_132 -6.041613073085129e1
 u_1_133 COST 1e0
 u_1_133 dth_2_133 4.1756906423784735e-5
 u_1_133 dda_2_133 -6.041613073085129e1
 u_1_134 COST 1e0
 u_1_134 dth_2_134 4.1756906423784735e-5
 u_1_134 dda_2_134 -6.041613073085129e1
 u_1_135 COST 1e0
 u_1_135 dth_2_135 4.1756906423784735e-5
 u_1_135 dda_2_135 -6.041613073085129e1
 u_1_136 COST 1e0
 u_1_136 dth_2_136 4.1756906423784735e-5
 u_1_136 dda_2_136 -6.041613073085129e1
 u_1_137 COST 1e0
 u_1_137 dth_2_137 4.1756906423784735e-5
 u_1_137 dda_2_137 -6.041613073085129e1
 u_1_138 COST 1e0
 u_1_138 dth_2_138 4.1756906423784735e-5
 u_1_138 dda_2_138 -6.041613073085129e1
 u_1_139 COST 1e0
 u_1_139 dth_2_139 4.1756906423784735e-5
 u_1_139 dda_2_139 -6.041613073085129e1
 u_1_140 COST 1e0
 u_1_140 dth_2_140 4.1756906423784735e-5
 u_1_140 dda_2_140 -6.041613073085129e1
 u_1_141 COST 1e0
 u_1_141 dth_2_141 4.1756906423784735e-5
 u_1_141 dda_2_141 -6.041613073085129e1
 u_1_142 COST 1e0
 u_1_142 dth_2_142 4.1756906423784735e-5
 u_1_142 dda_2_142 -6.041613073085129e1
 u_1_143 COST 1e0
 u_1_143 dth_2_143 4.1756906423784735e-5
 u_1_143 dda_2_143 -6.041613073085129e1
 u_1_144 COST 1e0
 u_1_144 dth_2_144 4.1756906423784735e-5
 u_1_144 dda_2_144 -6.041613073085129e1
 u_1_145 COST 1e0
 u_1_145 dth_2_145 4.1756906423784735e-5
 u_1_145 dda_2_145 -6.041613073085129e1
 u_1_146 COST 1e0
 u_1_146 dth_2_146 4.1756906423784735e-5
 u_1_146 dda_2_146 -6.041613073085129e1
 u_1_147 COST 1e0
 u_1_147 dth_2_147 4.1756906423784735e-5
 u_1_147 dda_2_147 -6.041613073085129e1
 u_1_148 COST 1e0
 u_1_148 dth_2_148 4.1756906423784735e-5
 u_1_148 dda_2_148 -6.041613073085129e1
 u_1_149 COST 1e0
 u_1_149 dth_2_149 4.1756906423784735e-5
 u_1_149 dda_2_149 -6.041613073085129e1
 u_1_150 COST 1e0
 u_1_150 dth_2_150 4.1756906423784735e-5
 u_1_150 dda_2_150 -6.041613073085129e1
 u_1_151 COST 1e0
 u_1_151 dth_2_151 4.1756906423784735e-5
 u_1_151 dda_2_151 -6.041613073085129e1
 u_1_152 COST 1e0
 u_1_152 dth_2_152 4.1756906423784735e-5
 u_1_152 dda_2_152 -6.041613073085129e1
 u_1_153 COST 1e0
 u_1_153 dth_2_153 4.1756906423784735e-5
 u_1_153 dda_2_153 -6.041613073085129e1
 u_1_154 COST 1e0
 u_1_154 dth_2_154 4.1756906423784735e-5
 u_1_154 dda_2_154 -6.041613073085129e1
 u_1_155 COST 1e0
 u_1_155 dth_2_155 4.1756906423784735e-5
 u_1_155 dda_2_155 -6.041613073085129e1
 u_1_156 COST 1e0
 u_1_156 dth_2_156 4.1756906423784735e-5
 u_1_156 dda_2_156 -6.041613073085129e1
 u_1_157 COST 1e0
 u_1_157 dth_2_157 4.1756906423784735e-5
 u_1_157 dda_2_157 -6.041613073085129e1
 u_1_158 COST 1e0
 u_1_158 dth_2_158 4.1756906423784735e-5
 u_1_158 dda_2_158 -6.041613073085129e1
 u_1_159 COST 1e0
 u_1_159 dth_2_159 4.1756906423784735e-5
 u_1_159 dda_2_159 -6.041613073085129e1
 u_1_160 COST 1e0
 u_1_160 dth_2_160 4.1756906423784735e-5
 u_1_160 dda_2_160 -6.041613073085129e1
 u_1_161 COST 1e0
 u_1_161 dth_2_161 4.1756906423784735e-5
 u_1_161 dda_2_161 -6.041613073085129e1
 u_1_162 COST 1e0
 u_1_162 dth_2_162 4.1756906423784735e-5
 u_1_162 dda_2_162 -6.041613073085129e1
 u_1_163 COST 1e0
 u_1_163 dth_2_163 4.1756906423784735e-5
 u_1_163 dda_2_163 -6.041613073085129e1
 u_1_164 COST 1e0
 u_1_164 dth_2_164 4.1756906423784735e-5
 u_1_164 dda_2_164 -6.041613073085129e1
 u_1_165 COST 1e0
 u_1_165 dth_2_165 4.1756906423784735e-5
 u_1_165 dda_2_165 -6.041613073085129e1
 u_1_166 COST 1e0
 u_1_166 dth_2_166 4.1756906423784735e-5
 u_1_166 dda_2_166 -6.041613073085129e1
 u_1_167 COST 1e0
 u_1_167 dth_2_167 4.1756906423784735e-5
 u_1_167 dda_2_167 -6.041613073085129e1
 u_1_168 COST 1e0
 u_1_168 dth_2_168 4.1756906423784735e-5
 u_1_168 dda_2_168 -6.041613073085129e1
 u_1_169 COST 1e0
 u_1_169 dth_2_169 4.1756906423784735e-5
 u_1_169 dda_2_169 -6.041613073085129e1
 u_1_170 COST 1e0
 u_1_170 dth_2_170 4.1756906423784735e-5
 u_1_170 dda_2_170 -6.041613073085129e1
 u_1_171 COST 1e0
 u_1_171 dth_2_171 4.1756906423784735e-5
 u_1_171 dda_2_171 -6.041613073085129e1
 u_1_172 COST 1e0
 u_1_172 dth_2_172 4.1756906423784735e-5
 u_1_172 dda_2_172 -6.041613073085129e1
 u_1_173 COST 1e0
 u_1_173 dth_2_173 4.1756906423784735e-5
 u_1_173 dda_2_173 -6.041613073085129e1
 u_1_174 COST 1e0
 u_1_174 dth_2_174 4.1756906423784735e-5
 u_1_174 dda_2_174 -6.041613073085129e1
 u_1_175 COST 1e0
 u_1_175 dth_2_175 4.1756906423784735e-5
 u_1_175 dda_2_175 -6.041613073085129e1
 u_1_176 COST 1e0
 u_1_176 dth_2_176 4.1756906423784735e-5
 u_1_176 dda_2_176 -6.041613073085129e1
 u_1_177 COST 1e0
 u_1_177 dth_2_177 4.1756906423784735e-5
 u_1_177 dda_2_177 -6.041613073085129e1
 u_1_178 COST 1e0
 u_1_178 dth_2_178 4.1756906423784735e-5
 u_1_178 dda_2_178 -6.041613073085129e1
 u_1_179 COST 1e0
 u_1_179 dth_2_179 4.1756906423784735e-5
 u_1_179 dda_2_179 -6.041613073085129e1
 u_1_180 COST 1e0
 u_1_180 dth_2_180 4.1756906423784735e-5
 u_1_180 dda_2_180 -6.041613073085129e1
 u_1_181 COST 1e0
 u_1_181 dth_2_181 4.1756906423784735e-5
 u_1_181 dda_2_181 -6.041613073085129e1
 u_1_182 COST 1e0
 u_1_182 dth_2_182 4.1756906423784735e-5
 u_1_182 dda_2_182 -6.041613073085129e1
 u_1_183 COST 1e0
 u_1_183 dth_2_183 4.1756906423784735e-5
 u_1_183 dda_2_183 -6.041613073085129e1
 u_1_184 COST 1e0
 u_1_184 dth_2_184 4.1756906423784735e-5
 u_1_184 dda_2_184 -6.041613073085129e1
 u_1_185 COST 1e0
 u_1_185 dth_2_185 4.1756906423784735e-5
 u_1_185 dda_2_185 -6.041613073085129e1
 u_1_186 COST 1e0
 u_1_186 dth_2_186 4.1756906423784735e-5
 u_1_186 dda_2_186 -6.041613073085129e1
 u_1_187 COST 1e0
 u_1_187 dth_2_187 4.1756906423784735e-5
 u_1_187 dda_2_187 -6.041613073085129e1
 u_1_188 COST 1e0
 u_1_188 dth_2_188 4.1756906423784735e-5
 u_1_188 dda_2_188 -6.041613073085129e1
 u_1_189 COST 1e0
 u_1_189 dth_2_189 4.1756906423784735e-5
 u_1_189 dda_2_189 -6.041613073085129e1
 u_1_190 COST 1e0
 u_1_190 dth_2_190 4.1756906423784735e-5
 u_1_190 dda_2_190 -6.041613073085129e1
 u_1_191 COST 1e0
 u_1_191 dth_2_191 4.1756906423784735e-5
 u_1_191 dda_2_191 -6.041613073085129e1
 u_1_192 COST 1e0
 u_1_192 dth_2_192 4.1756906423784735e-5
 u_1_192 dda_2_192 -6.041613073085129e1
 u_1_193 COST 1e0
 u_1_193 dth_2_193 4.1756906423784735e-5
 u_1_193 dda_2_193 -6.041613073085129e1
 u_1_194 COST 1e0
 u_1_194 dth_2_194 4.1756906423784735e-5
 u_1_194 dda_2_194 -6.041613073085129e1
 u_1_195 COST 1e0
 u_1_195 dth_2_195 4.1756906423784735e-5
 u_1_195 dda_2_195 -6.041613073085129e1
 u_1_196 COST 1e0
 u_1_196 dth_2_196 4.1756906423784735e-5
 u_1_196 dda_2_196 -6.041613073085129e1
 u_1_197 COST 1e0
 u_1_197 dth_2_197 4.1756906423784735e-5
 u_1_197 dda_2_197 -6.041613073085129e1
 u_1_198 COST 1e0
 u_1_198 dth_2_198 4.1756906423784735e-5
 u_1_198 dda_2_198 -6.041613073085129e1
 u_1_199 COST 1e0
 u_1_199 dth_2_199 4.1756906423784735e-5
 u_1_199 dda_2_199 -6.041613073085129e1
 u_1_200 COST 1e0
 u_1_200 dth_2_200 4.1756906423784735e-5
 u_1_200 dda_2_200 -6.041613073085129e1
 u_1_201 COST 1e0
 u_1_201 dth_2_201 4.1756906423784735e-5
 u_1_201 dda_2_201 -6.041613073085129e1
 u_1_202 COST 1e0
 u_1_202 dth_2_202 4.1756906423784735e-5
 u_1_202 dda_2_202 -6.041613073085129e1
 u_1_203 COST 1e0
 u_1_203 dth_2_203 4.1756906423784735e-5
 u_1_203 dda_2_203 -6.041613073085129e1
 u_1_204 COST 1e0
 u_1_204 dth_2_204 4.1756906423784735e-5
 u_1_204 dda_2_204 -6.041613073085129e1
 u_1_205 COST 1e0
 u_1_205 dth_2_205 4.1756906423784735e-5
 u_1_205 dda_2_205 -6.041613073085129e1
 u_1_206 COST 1e0
 u_1_206 dth_2_206 4.1756906423784735e-5
 u_1_206 dda_2_206 -6.041613073085129e1
 u_1_207 COST 1e0
 u_1_207 dth_2_207 4.1756906423784735e-5
 u_1_207 dda_2_207 -6.041613073085129e1
 u_1_208 COST 1e0
 u_1_208 dth_2_208 4.1756906423784735e-5
 u_1_208 dda_2_208 -6.041613073085129e1
 u_1_209 COST 1e0
 u_1_209 dth_2_209 4.1756906423784735e-5
 u_1_209 dda_2_209 -6.041613073085129e1
 u_1_210 COST 1e0
 u_1_210 dth_2_210 4.1756906423784735e-5
 u_1_210 dda_2_210 -6.041613073085129e1
 u_1_211 COST 1e0
 u_1_211 dth_2_211 4.1756906423784735e-5
 u_1_211 dda_2_211 -6.041613073085129e1
 u_1_212 COST 1e0
 u_1_212 dth_2_212 4.1756906423784735e-5
 u_1_212 dda_2_212 -6.041613073085129e1
 u_1_213 COST 1e0
 u_1_213 dth_2_213 4.1756906423784735e-5
 u_1_213 dda_2_213 -6.041613073085129e1
 u_1_214 COST 1e0
 u_1_214 dth_2_214 4.1756906423784735e-5
 u_1_214 dda_2_214 -6.041613073085129e1
 u_1_215 COST 1e0
 u_1_215 dth_2_215 4.1756906423784735e-5
 u_1_215 dda_2_215 -6.041613073085129e1
 u_1_216 COST 1e0
 u_1_216 dth_2_216 4.1756906423784735e-5
 u_1_216 dda_2_216 -6.041613073085129e1
 u_1_217 COST 1e0
 u_1_217 dth_2_217 4.1756906423784735e-5
 u_1_217 dda_2_217 -6.041613073085129e1
 u_1_218 COST 1e0
 u_1_218 dth_2_218 4.1756906423784735e-5
 u_1_218 dda_2_218 -6.041613073085129e1
 u_1_219 COST 1e0
 u_1_219 dth_2_219 4.1756906423784735e-5
 u_1_219 dda_2_219 -6.041613073085129e1
 u_1_220 COST 1e0
 u_1_220 dth_2_220 4.1756906423784735e-5
 u_1_220 dda_2_220 -6.041613073085129e1
 u_1_221 COST 1e0
 u_1_221 dth_2_221 4.1756906423784735e-5
 u_1_221 dda_2_221 -6.041613073085129e1
 u_1_222 COST 1e0
 u_1_222 dth_2_222 4.1756906423784735e-5
 u_1_222 dda_2_222 -6.041613073085129e1
 u_1_223 COST 1e0
 u_1_223 dth_2_223 4.1756906423784735e-5
 u_1_223 dda_2_223 -6.041613073085129e1
 u_1_224 COST 1e0
 u_1_224 dth_2_224 4.1756906423784735e-5
 u_1_224 dda_2_224 -6.041613073085129e1
 u_1_225 COST 1e0
 u_1_225 dth_2_225 4.1756906423784735e-5
 u_1_225 dda_2_225 -6.041613073085129e1
 u_1_226 COST 1e0
 u_1_226 dth_2_226 4.1756906423784735e-5
 u_1_226 dda_2_226 -6.041613073085129e1
 u_1_227 COST 1e0
 u_1_227 dth_2_227 4.1756906423784735e-5
 u_1_227 dda_2_227 -6.041613073085129e1
 u_1_228 COST 1e0
 u_1_228 dth_2_228 4.1756906423784735e-5
 u_1_228 dda_2_228 -6.041613073085129e1
 u_1_229 COST 1e0
 u_1_229 dth_2_229 4.1756906423784735e-5
 u_1_229 dda_2_229 -6.041613073085129e1
 u_1_230 COST 1e0
 u_1_230 dth_2_230 4.1756906423784735e-5
 u_1_230 dda_2_230 -6.041613073085129e1
 u_1_231 COST 1e0
 u_1_231 dth_2_231 4.1756906423784735e-5
 u_1_231 dda_2_231 -6.041613073085129e1
 u_1_232 COST 1e0
 u_1_232 dth_2_232 4.1756906423784735e-5
 u_1_232 dda_2_232 -6.041613073085129e1
 u_1_233 COST 1e0
 u_1_233 dth_2_233 4.1756906423784735e-5
 u_1_233 dda_2_233 -6.041613073085129e1
 u_1_234 COST 1e0
 u_1_234 dth_2_234 4.1756906423784735e-5
 u_1_234 dda_2_234 -6.041613073085129e1
 u_1_235 COST 1e0
 u_1_235 dth_2_235 4.1756906423784735e-5
 u_1_235 dda_2_235 -6.041613073085129e1
 u_1_236 COST 1e0
 u_1_236 dth_2_236 4.1756906423784735e-5
 u_1_236 dda_2_236 -6.041613073085129e1
 u_1_237 COST 1e0
 u_1_237 dth_2_237 4.1756906423784735e-5
 u_1_237 dda_2_237 -6.041613073085129e1
 u_1_238 COST 1e0
 u_1_238 dth_2_238 4.1756906423784735e-5
 u_1_238 dda_2_238 -6.041613073085129e1
 u_1_239 COST 1e0
 u_1_239 dth_2_239 4.1756906423784735e-5
 u_1_239 dda_2_239 -6.041613073085129e1
 u_1_240 COST 1e0
 u_1_240 dth_2_240 4.1756906423784735e-5
 u_1_240 dda_2_240 -6.041613073085129e1
 u_1_241 COST 1e0
 u_1_241 dth_2_241 4.1756906423784735e-5
 u_1_241 dda_2_241 -6.041613073085129e1
 u_1_242 COST 1e0
 u_1_242 dth_2_242 4.1756906423784735e-5
 u_1_242 dda_2_242 -6.041613073085129e1
 u_1_243 COST 1e0
 u_1_243 dth_2_243 4.1756906423784735e-5
 u_1_243 dda_2_243 -6.041613073085129e1
 u_1_244 COST 1e0
 u_1_244 dth_2_244 4.1756906423784735e-5
 u_1_244 dda_2_244 -6.041613073085129e1
 u_1_245 COST 1e0
 u_1_245 dth_2_245 4.1756906423784735e-5
 u_1_245 dda_2_245 -6.041613073085129e1
 u_1_246 COST 1e0
 u_1_246 dth_2_246 4.1756906423784735e-5
 u_1_246 dda_2_246 -6.041613073085129e1
 u_1_247 COST 1e0
 u_1_247 dth_2_247 4.1756906423784735e-5
 u_1_247 dda_2_247 -6.041613073085129e1
 u_1_248 COST 1e0
 u_1_248 dth_2_248 4.1756906423784735e-5
 u_1_248 dda_2_248 -6.041613073085129e1
 u_1_249 COST 1e0
 u_1_249 dth_2_249 4.1756906423784735e-5
 u_1_249 dda_2_249 -6.041613073085129e1
 u_1_250 COST 1e0
 u_1_250 dth_2_250 4.1756906423784735e-5
 u_1_250 dda_2_250 -6.041613073085129e1
 u_1_251 COST 1e0
 u_1_251 dth_2_251 4.1756906423784735e-5
 u_1_251 dda_2_251 -6.041613073085129e1
 u_1_252 COST 1e0
 u_1_252 dth_2_252 4.1756906423784735e-5
 u_1_252 dda_2_252 -6.041613073085129e1
 u_1_253 COST 1e0
 u_1_253 dth_2_253 4.1756906423784735e-5
 u_1_253 dda_2_253 -6.041613073085129e1
 u_1_254 COST 1e0
 u_1_254 dth_2_254 4.1756906423784735e-5
 u_1_254 dda_2_254 -6.041613073085129e1
 u_1_255 COST 1e0
 u_1_255 dth_2_255 4.1756906423784735e-5
 u_1_255 dda_2_255 -6.041613073085129e1
 u_1_256 COST 1e0
 u_1_256 dth_2_256 4.1756906423784735e-5
 u_1_256 dda_2_256 -6.041613073085129e1
 u_1_257 COST 1e0
 u_1_257 dth_2_257 4.1756906423784735e-5
 u_1_257 dda_2_257 -6.041613073085129e1
 u_1_258 COST 1e0
 u_1_258 dth_2_258 4.1756906423784735e-5
 u_1_258 dda_2_258 -6.041613073085129e1
 u_1_259 COST 1e0
 u_1_259 dth_2_259 4.1756906423784735e-5
 u_1_259 dda_2_259 -6.041613073085129e1
 u_1_260 COST 1e0
 u_1_260 dth_2_260 4.1756906423784735e-5
 u_1_260 dda_2_260 -6.041613073085129e1
 u_1_261 COST 1e0
 u_1_261 dth_2_261 4.1756906423784735e-5
 u_1_261 dda_2_261 -6.041613073085129e1
 u_1_262 COST 1e0
 u_1_262 dth_2_262 4.1756906423784735e-5
 u_1_262 dda_2_262 -6.041613073085129e1
 u_1_263 COST 1e0
 u_1_263 dth_2_263 4.1756906423784735e-5
 u_1_263 dda_2_263 -6.041613073085129e1
 u_1_264 COST 1e0
 u_1_264 dth_2_264 4.1756906423784735e-5
 u_1_264 dda_2_264 -6.041613073085129e1
 u_1_265 COST 1e0
 u_1_265 dth_2_265 4.1756906423784735e-5
 u_1_265 dda_2_265 -6.041613073085129e1
 u_1_266 COST 1e0
 u_1_266 dth_2_266 4.1756906423784735e-5
 u_1_266 dda_2_266 -6.041613073085129e1
 u_1_267 COST 1e0
 u_1_267 dth_2_267 4.1756906423784735e-5
 u_1_267 dda_2_267 -6.041613073085129e1
 u_1_268 COST 1e0
 u_1_268 dth_2_268 4.1756906423784735e-5
 u_1_268 dda_2_268 -6.041613073085129e1
 u_1_269 COST 1e0
 u_1_269 dth_2_269 4.1756906423784735e-5
 u_1_269 dda_2_269 -6.041613073085129e1
 u_1_270 COST 1e0
 u_1_270 dth_2_270 4.1756906423784735e-5
 u_1_270 dda_2_270 -6.041613073085129e1
 u_1_271 COST 1e0
 u_1_271 dth_2_271 4.1756906423784735e-5
 u_1_271 dda_2_271 -6.041613073085129e1
 u_1_272 COST 1e0
 u_1_272 dth_2_272 4.1756906423784735e-5
 u_1_272 dda_2_272 -6.041613073085129e1
 u_1_273 COST 1e0
 u_1_273 dth_2_273 4.1756906423784735e-5
 u_1_273 dda_2_273 -6.041613073085129e1
 u_1_274 COST 1e0
 u_1_274 dth_2_274 4.1756906423784735e-5
 u_1_274 dda_2_274 -6.041613073085129e1
 u_1_275 COST 1e0
 u_1_275 dth_2_275 4.1756906423784735e-5
 u_1_275 dda_2_275 -6.041613073085129e1
 u_1_276 COST 1e0
 u_1_276 dth_2_276 4.1756906423784735e-5
 u_1_276 dda_2_276 -6.041613073085129e1
 u_1_277 COST 1e0
 u_1_277 dth_2_277 4.1756906423784735e-5
 u_1_277 dda_2_277 -6.041613073085129e1
 u_1_278 COST 1e0
 u_1_278 dth_2_278 4.1756906423784735e-5
 u_1_278 dda_2_278 -6.041613073085129e1
 u_1_279 COST 1e0
 u_1_279 dth_2_279 4.1756906423784735e-5
 u_1_279 dda_2_279 -6.041613073085129e1
 u_1_280 COST 1e0
 u_1_280 dth_2_280 4.1756906423784735e-5
 u_1_280 dda_2_280 -6.041613073085129e1
 u_1_281 COST 1e0
 u_1_281 dth_2_281 4.1756906423784735e-5
 u_1_281 dda_2_281 -6.041613073085129e1
 u_1_282 COST 1e0
 u_1_282 dth_2_282 4.1756906423784735e-5
 u_1_282 dda_2_282 -6.041613073085129e1
 u_1_283 COST 1e0
 u_1_283 dth_2_283 4.1756906423784735e-5
 u_1_283 dda_2_283 -6.041613073085129e1
 u_1_284 COST 1e0
 u_1_284 dth_2_284 4.1756906423784735e-5
 u_1_284 dda_2_284 -6.041613073085129e1
 u_1_285 COST 1e0
 u_1_285 dth_2_285 4.1756906423784735e-5
 u_1_285 dda_2_285 -6.041613073085129e1
 u_1_286 COST 1e0
 u_1_286 dth_2_286 4.1756906423784735e-5
 u_1_286 dda_2_286 -6.041613073085129e1
 u_1_287 COST 1e0
 u_1_287 dth_2_287 4.1756906423784735e-5
 u_1_287 dda_2_287 -6.041613073085129e1
 u_1_288 COST 1e0
 u_1_288 dth_2_288 4.1756906423784735e-5
 u_1_288 dda_2_288 -6.041613073085129e1
 u_1_289 COST 1e0
 u_1_289 dth_2_289 4.1756906423784735e-5
 u_1_289 dda_2_289 -6.041613073085129e1
 u_1_290 COST 1e0
 u_1_290 dth_2_290 4.1756906423784735e-5
 u_1_290 dda_2_290 -6.041613073085129e1
 u_1_291 COST 1e0
 u_1_291 dth_2_291 4.1756906423784735e-5
 u_1_291 dda_2_291 -6.041613073085129e1
 u_1_292 COST 1e0
 u_1_292 dth_2_292 4.1756906423784735e-5
 u_1_292 dda_2_292 -6.041613073085129e1
 u_1_293 COST 1e0
 u_1_293 dth_2_293 4.1756906423784735e-5
 u_1_293 dda_2_293 -6.041613073085129e1
 u_1_294 COST 1e0
 u_1_294 dth_2_294 4.1756906423784735e-5
 u_1_294 dda_2_294 -6.041613073085129e1
 u_1_295 COST 1e0
 u_1_295 dth_2_295 4.1756906423784735e-5
 u_1_295 dda_2_295 -6.041613073085129e1
 u_1_296 COST 1e0
 u_1_296 dth_2_296 4.1756906423784735e-5
 u_1_296 dda_2_296 -6.041613073085129e1
 u_1_297 COST 1e0
 u_1_297 dth_2_297 4.1756906423784735e-5
 u_1_297 dda_2_297 -6.041613073085129e1
 u_1_298 COST 1e0
 u_1_298 dth_2_298 4.1756906423784735e-5
 u_1_298 dda_2_298 -6.041613073085129e1
 u_1_299 COST 1e0
 u_1_299 dth_2_299 4.1756906423784735e-5
 u_1_299 dda_2_299 -6.041613073085129e1
 u_1_300 COST 1e0
 u_1_300 dth_2_300 4.1756906423784735e-5
 u_1_300 dda_2_300 -6.041613073085129e1
 u_1_301 COST 1e0
 u_1_301 dth_2_301 4.1756906423784735e-5
 u_1_301 dda_2_301 -6.041613073085129e1
 u_1_302 COST 1e0
 u_1_302 dth_2_302 4.1756906423784735e-5
 u_1_302 dda_2_302 -6.041613073085129e1
 u_1_303 COST 1e0
 u_1_303 dth_2_303 4.1756906423784735e-5
 u_1_303 dda_2_303 -6.041613073085129e1
 u_1_304 COST 1e0
 u_1_304 dth_2_304 4.1756906423784735e-5
 u_1_304 dda_2_304 -6.041613073085129e1
 u_1_305 COST 1e0
 u_1_305 dth_2_305 4.1756906423784735e-5
 u_1_305 dda_2_305 -6.041613073085129e1
 u_1_306 COST 1e0
 u_1_306 dth_2_306 4.1756906423784735e-5
 u_1_306 dda_2_306 -6.041613073085129e1
 u_1_307 COST 1e0
 u_1_307 dth_2_307 4.1756906423784735e-5
 u_1_307 dda_2_307 -6.041613073085129e1
 u_1_308 COST 1e0
 u_1_308 dth_2_308 4.1756906423784735e-5
 u_1_308 dda_2_308 -6.041613073085129e1
 u_1_309 COST 1e0
 u_1_309 dth_2_309 4.1756906423784735e-5
 u_1_309 dda_2_309 -6.041613073085129e1
 u_1_310 COST 1e0
 u_1_310 dth_2_310 4.1756906423784735e-5
 u_1_310 dda_2_310 -6.041613073085129e1
 u_1_311 COST 1e0
 u_1_311 dth_2_311 4.1756906423784735e-5
 u_1_311 dda_2_311 -6.041613073085129e1
 u_1_312 COST 1e0
 u_1_312 dth_2_312 4.1756906423784735e-5
 u_1_312 dda_2_312 -6.041613073085129e1
 u_1_313 COST 1e0
 u_1_313 dth_2_313 4.1756906423784735e-5
 u_1_313 dda_2_313 -6.041613073085129e1
 u_1_314 COST 1e0
 u_1_314 dth_2_314 4.1756906423784735e-5
 u_1_314 dda_2_314 -6.041613073085129e1
 u_1_315 COST 1e0
 u_1_315 dth_2_315 4.1756906423784735e-5
 u_1_315 dda_2_315 -6.041613073085129e1
 u_1_316 COST 1e0
 u_1_316 dth_2_316 4.1756906423784735e-5
 u_1_316 dda_2_316 -6.041613073085129e1
 u_1_317 COST 1e0
 u_1_317 dth_2_317 4.1756906423784735e-5
 u_1_317 dda_2_317 -6.041613073085129e1
 u_1_318 COST 1e0
 u_1_318 dth_2_318 4.1756906423784735e-5
 u_1_318 dda_2_318 -6.041613073085129e1
 u_1_319 COST 1e0
 u_1_319 dth_2_319 4.1756906423784735e-5
 u_1_319 dda_2_319 -6.041613073085129e1
 u_1_320 COST 1e0
 u_1_320 dth_2_320 4.1756906423784735e-5
 u_1_320 dda_2_320 -6.041613073085129e1
 u_1_321 COST 1e0
 u_1_321 dth_2_321 4.1756906423784735e-5
 u_1_321 dda_2_321 -6.041613073085129e1
 u_1_322 COST 1e0
 u_1_322 dth_2_322 4.1756906423784735e-5
 u_1_322 dda_2_322 -6.041613073085129e1
 u_1_323 COST 1e0
 u_1_323 dth_2_323 4.1756906423784735e-5
 u_1_323 dda_2_323 -6.041613073085129e1
 u_1_324 COST 1e0
 u_1_324 dth_2_324 4.1756906423784735e-5
 u_1_324 dda_2_324 -6.041613073085129e1
 u_1_325 COST 1e0
 u_1_325 dth_2_325 4.1756906423784735e-5
 u_1_325 dda_2_325 -6.041613073085129e1
 u_1_326 COST 1e0
 u_1_326 dth_2_326 4.1756906423784735e-5
 u_1_326 dda_2_326 -6.041613073085129e1
 u_1_327 COST 1e0
 u_1_327 dth_2_327 4.1756906423784735e-5
 u_1_327 dda_2_327 -6.041613073085129e1
 u_1_328 COST 1e0
 u_1_328 dth_2_328 4.1756906423784735e-5
 u_1_328 dda_2_328 -6.041613073085129e1
 u_1_329 COST 1e0
 u_1_329 dth_2_329 4.1756906423784735e-5
 u_1_329 dda_2_329 -6.041613073085129e1
 u_1_330 COST 1e0
 u_1_330 dth_2_330 4.1756906423784735e-5
 u_1_330 dda_2_330 -6.041613073085129e1
 u_1_331 COST 1e0
 u_1_331 dth_2_331 4.1756906423784735e-5
 u_1_331 dda_2_331 -6.041613073085129e1
 u_1_332 COST 1e0
 u_1_332 dth_2_332 4.1756906423784735e-5
 u_1_332 dda_2_332 -6.041613073085129e1
 u_1_333 COST 1e0
 u_1_333 dth_2_333 4.1756906423784735e-5
 u_1_333 dda_2_333 -6.041613073085129e1
 u_1_334 COST 1e0
 u_1_334 dth_2_334 4.1756906423784735e-5
 u_1_334 dda_2_334 -6.041613073085129e1
 u_1_335 COST 1e0
 u_1_335 dth_2_335 4.1756906423784735e-5
 u_1_335 dda_2_335 -6.041613073085129e1
 u_1_336 COST 1e0
 u_1_336 dth_2_336 4.1756906423784735e-5
 u_1_336 dda_2_336 -6.041613073085129e1
 u_1_337 COST 1e0
 u_1_337 dth_2_337 4.1756906423784735e-5
 u_1_337 dda_2_337 -6.041613073085129e1
 u_1_338 COST 1e0
 u_1_338 dth_2_338 4.1756906423784735e-5
 u_1_338 dda_2_338 -6.041613073085129e1
 u_1_339 COST 1e0
 u_1_339 dth_2_339 4.1756906423784735e-5
 u_1_339 dda_2_339 -6.041613073085129e1
 u_1_340 COST 1e0
 u_1_340 dth_2_340 4.1756906423784735e-5
 u_1_340 dda_2_340 -6.041613073085129e1
 u_1_341 COST 1e0
 u_1_341 dth_2_341 4.1756906423784735e-5
 u_1_341 dda_2_341 -6.041613073085129e1
 u_1_342 COST 1e0
 u_1_342 dth_2_342 4.1756906423784735e-5
 u_1_342 dda_2_342 -6.041613073085129e1
 u_1_343 COST 1e0
 u_1_343 dth_2_343 4.1756906423784735e-5
 u_1_343 dda_2_343 -6.041613073085129e1
 u_1_344 COST 1e0
 u_1_344 dth_2_344 4.1756906423784735e-5
 u_1_344 dda_2_344 -6.041613073085129e1
 u_1_345 COST 1e0
 u_1_345 dth_2_345 4.1756906423784735e-5
 u_1_345 dda_2_345 -6.041613073085129e1
 u_1_346 COST 1e0
 u_1_346 dth_2_346 4.1756906423784735e-5
 u_1_346 dda_2_346 -6.041613073085129e1
 u_1_347 COST 1e0
 u_1_347 dth_2_347 4.1756906423784735e-5
 u_1_347 dda_2_347 -6.041613073085129e1
 u_1_348 COST 1e0
 u_1_348 dth_2_348 4.1756906423784735e-5
 u_1_348 dda_2_348 -6.041613073085129e1
 u_1_349 COST 1e0
 u_1_349 dth_2_349 4.1756906423784735e-5
 u_1_349 dda_2_349 -6.041613073085129e1
 u_1_350 COST 1e0
 u_1_350 dth_2_350 4.1756906423784735e-5
 u_1_350 dda_2_350 -6.041613073085129e1
 u_1_351 COST 1e0
 u_1_351 dth_2_351 4.1756906423784735e-5
 u_1_351 dda_2_351 -6.041613073085129e1
 u_1_352 COST 1e0
 u_1_352 dth_2_352 4.1756906423784735e-5
 u_1_352 dda_2_352 -6.041613073085129e1
 u_1_353 COST 1e0
 u_1_353 dth_2_353 4.1756906423784735e-5
 u_1_353 dda_2_353 -6.041613073085129e1
 u_1_354 COST 1e0
 u_1_354 dth_2_354 4.1756906423784735e-5
 u_1_354 dda_2_354 -6.041613073085129e1
 u_1_355 COST 1e0
 u_1_355 dth_2_355 4.1756906423784735e-5
 u_1_355 dda_2_355 -6.041613073085129e1
 u_1_356 COST 1e0
 u_1_356 dth_2_356 4.1756906423784735e-5
 u_1_356 dda_2_356 -6.041613073085129e1
 u_1_357 COST 1e0
 u_1_357 dth_2_357 4.1756906423784735e-5
 u_1_357 dda_2_357 -6.041613073085129e1
 u_1_358 COST 1e0
 u_1_358 dth_2_358 4.1756906423784735e-5
 u_1_358 dda_2_358 -6.041613073085129e1
 u_1_359 COST 1e0
 u_1_359 dth_2_359 4.1756906423784735e-5
 u_1_359 dda_2_359 -6.041613073085129e1
 u_1_360 COST 1e0
 u_1_360 dth_2_360 4.1756906423784735e-5
 u_1_360 dda_2_360 -6.041613073085129e1
 u_1_361 COST 1e0
 u_1_361 dth_2_361 4.1756906423784735e-5
 u_1_361 dda_2_361 -6.041613073085129e1
 u_1_362 COST 1e0
 u_1_362 dth_2_362 4.1756906423784735e-5
 u_1_362 dda_2_362 -6.041613073085129e1
 u_1_363 COST 1e0
 u_1_363 dth_2_363 4.1756906423784735e-5
 u_1_363 dda_2_363 -6.041613073085129e1
 u_1_364 COST 1e0
 u_1_364 dth_2_364 4.1756906423784735e-5
 u_1_364 dda_2_364 -6.041613073085129e1
 u_1_365 COST 1e0
 u_1_365 dth_2_365 4.1756906423784735e-5
 u_1_365 dda_2_365 -6.041613073085129e1
 u_1_366 COST 1e0
 u_1_366 dth_2_366 4.1756906423784735e-5
 u_1_366 dda_2_366 -6.041613073085129e1
 u_1_367 COST 1e0
 u_1_367 dth_2_367 4.1756906423784735e-5
 u_1_367 dda_2_367 -6.041613073085129e1
 u_1_368 COST 1e0
 u_1_368 dth_2_368 4.1756906423784735e-5
 u_1_368 dda_2_368 -6.041613073085129e1
 u_1_369 COST 1e0
 u_1_369 dth_2_369 4.1756906423784735e-5
 u_1_369 dda_2_369 -6.041613073085129e1
 u_1_370 COST 1e0
 u_1_370 dth_2_370 4.1756906423784735e-5
 u_1_370 dda_2_370 -6.041613073085129e1
 u_1_371 COST 1e0
 u_1_371 dth_2_371 4.1756906423784735e-5
 u_1_371 dda_2_371 -6.041613073085129e1
 u_1_372 COST 1e0
 u_1_372 dth_2_372 4.1756906423784735e-5
 u_1_372 dda_2_372 -6.041613073085129e1
 u_1_373 COST 1e0
 u_1_373 dth_2_373 4.1756906423784735e-5
 u_1_373 dda_2_373 -6.041613073085129e1
 u_1_374 COST 1e0
 u_1_374 dth_2_374 4.1756906423784735e-5
 u_1_374 dda_2_374 -6.041613073085129e1
 u_1_375 COST 1e0
 u_1_375 dth_2_375 4.1756906423784735e-5
 u_1_375 dda_2_375 -6.041613073085129e1
 u_1_376 COST 1e0
 u_1_376 dth_2_376 4.1756906423784735e-5
 u_1_376 dda_2_376 -6.041613073085129e1
 u_1_377 COST 1e0
 u_1_377 dth_2_377 4.1756906423784735e-5
 u_1_377 dda_2_377 -6.041613073085129e1
 u_1_378 COST 1e0
 u_1_378 dth_2_378 4.1756906423784735e-5
 u_1_378 dda_2_378 -6.041613073085129e1
 u_1_379 COST 1e0
 u_1_379 dth_2_379 4.1756906423784735e-5
 u_1_379 dda_2_379 -6.041613073085129e1
 u_1_380 COST 1e0
 u_1_380 dth_2_380 4.1756906423784735e-5
 u_1_380 dda_2_380 -6.041613073085129e1
 u_1_381 COST 1e0
 u_1_381 dth_2_381 4.1756906423784735e-5
 u_1_381 dda_2_381 -6.041613073085129e1
 u_1_382 COST 1e0
 u_1_382 dth_2_382 4.1756906423784735e-5
 u_1_382 dda_2_382 -6.041613073085129e1
 u_1_383 COST 1e0
 u_1_383 dth_2_383 4.1756906423784735e-5
 u_1_383 dda_2_383 -6.041613073085129e1
 u_1_384 COST 1e0
 u_1_384 dth_2_384 4.1756906423784735e-5
 u_1_384 dda_2_384 -6.041613073085129e1
 u_1_385 COST 1e0
 u_1_385 dth_2_385 4.1756906423784735e-5
 u_1_385 dda_2_385 -6.041613073085129e1
 u_1_386 COST 1e0
 u_1_386 dth_2_386 4.1756906423784735e-5
 u_1_386 dda_2_386 -6.041613073085129e1
 u_1_387 COST 1e0
 u_1_387 dth_2_387 4.1756906423784735e-5
 u_1_387 dda_2_387 -6.041613073085129e1
 u_1_388 COST 1e0
 u_1_388 dth_2_388 4.1756906423784735e-5
 u_1_388 dda_2_388 -6.041613073085129e1
 u_1_389 COST 1e0
 u_1_389 dth_2_389 4.1756906423784735e-5
 u_1_389 dda_2_389 -6.041613073085129e1
 u_1_390 COST 1e0
 u_1_390 dth_2_390 4.1756906423784735e-5
 u_1_390 dda_2_390 -6.041613073085129e1
 u_1_391 COST 1e0
 u_1_391 dth_2_391 4.1756906423784735e-5
 u_1_391 dda_2_391 -6.041613073085129e1
 u_1_392 COST 1e0
 u_1_392 dth_2_392 4.1756906423784735e-5
 u_1_392 dda_2_392 -6.041613073085129e1
 u_1_393 COST 1e0
 u_1_393 dth_2_393 4.1756906423784735e-5
 u_1_393 dda_2_393 -6.041613073085129e1
 u_1_394 COST 1e0
 u_1_394 dth_2_394 4.1756906423784735e-5
 u_1_394 dda_2_394 -6.041613073085129e1
 u_1_395 COST 1e0
 u_1_395 dth_2_395 4.1756906423784735e-5
 u_1_395 dda_2_395 -6.041613073085129e1
 u_1_396 COST 1e0
 u_1_396 dth_2_396 4.1756906423784735e-5
 u_1_396 dda_2_396 -6.041613073085129e1
 u_1_397 COST 1e0
 u_1_397 dth_2_397 4.1756906423784735e-5
 u_1_397 dda_2_397 -6.041613073085129e1
 u_1_398 COST 1e0
 u_1_398 dth_2_398 4.1756906423784735e-5
 u_1_398 dda_2_398 -6.041613073085129e1
 u_1_399 COST 1e0
 u_1_399 dth_2_399 4.1756906423784735e-5
 u_1_399 dda_2_399 -6.041613073085129e1
 u_1_400 COST 1e0
 u_1_400 dth_2_400 4.1756906423784735e-5
 u_1_400 dda_2_400 -6.041613073085129e1
 u_1_401 COST 1e0
 u_1_401 dth_2_401 4.1756906423784735e-5
 u_1_401 dda_2_401 -6.041613073085129e1
 u_1_402 COST 1e0
 u_1_402 dth_2_402 4.1756906423784735e-5
 u_1_402 dda_2_402 -6.041613073085129e1
 u_1_403 COST 1e0
 u_1_403 dth_2_403 4.1756906423784735e-5
 u_1_403 dda_2_403 -6.041613073085129e1
 u_1_404 COST 1e0
 u_1_404 dth_2_404 4.1756906423784735e-5
 u_1_404 dda_2_404 -6.041613073085129e1
 u_1_405 COST 1e0
 u_1_405 dth_2_405 4.1756906423784735e-5
 u_1_405 dda_2_405 -6.041613073085129e1
 u_1_406 COST 1e0
 u_1_406 dth_2_406 4.1756906423784735e-5
 u_1_406 dda_2_406 -6.041613073085129e1
 u_1_407 COST 1e0
 u_1_407 dth_2_407 4.1756906423784735e-5
 u_1_407 dda_2_407 -6.041613073085129e1
 u_1_408 COST 1e0
 u_1_408 dth_2_408 4.1756906423784735e-5
 u_1_408 dda_2_408 -6.041613073085129e1
 u_1_409 COST 1e0
 u_1_409 dth_2_409 4.1756906423784735e-5
 u_1_409 dda_2_409 -6.041613073085129e1
 u_1_410 COST 1e0
 u_1_410 dth_2_410 4.1756906423784735e-5
 u_1_410 dda_2_410 -6.041613073085129e1
 u_1_411 COST 1e0
 u_1_411 dth_2_411 4.1756906423784735e-5
 u_1_411 dda_2_411 -6.041613073085129e1
 u_1_412 COST 1e0
 u_1_412 dth_2_412 4.1756906423784735e-5
 u_1_412 dda_2_412 -6.041613073085129e1
 u_1_413 COST 1e0
 u_1_413 dth_2_413 4.1756906423784735e-5
 u_1_413 dda_2_413 -6.041613073085129e1
 u_1_414 COST 1e0
 u_1_414 dth_2_414 4.1756906423784735e-5
 u_1_414 dda_2_414 -6.041613073085129e1
 u_1_415 COST 1e0
 u_1_415 dth_2_415 4.1756906423784735e-5
 u_1_415 dda_2_415 -6.041613073085129e1
 u_1_416 COST 1e0
 u_1_416 dth_2_416 4.1756906423784735e-5
 u_1_416 dda_2_416 -6.041613073085129e1
 u_1_417 COST 1e0
 u_1_417 dth_2_417 4.1756906423784735e-5
 u_1_417 dda_2_417 -6.041613073085129e1
 u_1_418 COST 1e0
 u_1_418 dth_2_418 4.1756906423784735e-5
 u_1_418 dda_2_418 -6.041613073085129e1
 u_1_419 COST 1e0
 u_1_419 dth_2_419 4.1756906423784735e-5
 u_1_419 dda_2_419 -6.041613073085129e1
 u_1_420 COST 1e0
 u_1_420 dth_2_420 4.1756906423784735e-5
 u_1_420 dda_2_420 -6.041613073085129e1
 u_1_421 COST 1e0
 u_1_421 dth_2_421 4.1756906423784735e-5
 u_1_421 dda_2_421 -6.041613073085129e1
 u_1_422 COST 1e0
 u_1_422 dth_2_422 4.1756906423784735e-5
 u_1_422 dda_2_422 -6.041613073085129e1
 u_1_423 COST 1e0
 u_1_423 dth_2_423 4.1756906423784735e-5
 u_1_423 dda_2_423 -6.041613073085129e1
 u_1_424 COST 1e0
 u_1_424 dth_2_424 4.1756906423784735e-5
 u_1_424 dda_2_424 -6.041613073085129e1
 u_1_425 COST 1e0
 u_1_425 dth_2_425 4.1756906423784735e-5
 u_1_425 dda_2_425 -6.041613073085129e1
 u_1_426 COST 1e0
 u_1_426 dth_2_426 4.1756906423784735e-5
 u_1_426 dda_2_426 -6.041613073085129e1
 u_1_427 COST 1e0
 u_1_427 dth_2_427 4.1756906423784735e-5
 u_1_427 dda_2_427 -6.041613073085129e1
 u_1_428 COST 1e0
 u_1_428 dth_2_428 4.1756906423784735e-5
 u_1_428 dda_2_428 -6.041613073085129e1
 u_1_429 COST 1e0
 u_1_429 dth_2_429 4.1756906423784735e-5
 u_1_429 dda_2_429 -6.041613073085129e1
 u_1_430 COST 1e0
 u_1_430 dth_2_430 4.1756906423784735e-5
 u_1_430 dda_2_430 -6.041613073085129e1
 u_1_431 COST 1e0
 u_1_431 dth_2_431 4.1756906423784735e-5
 u_1_431 dda_2_431 -6.041613073085129e1
 u_1_432 COST 1e0
 u_1_432 dth_2_432 4.1756906423784735e-5
 u_1_432 dda_2_432 -6.041613073085129e1
 u_1_433 COST 1e0
 u_1_433 dth_2_433 4.1756906423784735e-5
 u_1_433 dda_2_433 -6.041613073085129e1
 u_1_434 COST 1e0
 u_1_434 dth_2_434 4.1756906423784735e-5
 u_1_434 dda_2_434 -6.041613073085129e1
 u_1_435 COST 1e0
 u_1_435 dth_2_435 4.1756906423784735e-5
 u_1_435 dda_2_435 -6.041613073085129e1
 u_1_436 COST 1e0
 u_1_436 dth_2_436 4.1756906423784735e-5
 u_1_436 dda_2_436 -6.041613073085129e1
 u_1_437 COST 1e0
 u_1_437 dth_2_437 4.1756906423784735e-5
 u_1_437 dda_2_437 -6.041613073085129e1
 u_1_438 COST 1e0
 u_1_438 dth_2_438 4.1756906423784735e-5
 u_1_438 dda_2_438 -6.041613073085129e1
 u_1_439 COST 1e0
 u_1_439 dth_2_439 4.1756906423784735e-5
 u_1_439 dda_2_439 -6.041613073085129e1
 u_1_440 COST 1e0
 u_1_440 dth_2_440 4.1756906423784735e-5
 u_1_440 dda_2_440 -6.041613073085129e1
 u_1_441 COST 1e0
 u_1_441 dth_2_441 4.1756906423784735e-5
 u_1_441 dda_2_441 -6.041613073085129e1
 u_1_442 COST 1e0
 u_1_442 dth_2_442 4.1756906423784735e-5
 u_1_442 dda_2_442 -6.041613073085129e1
 u_1_443 COST 1e0
 u_1_443 dth_2_443 4.1756906423784735e-5
 u_1_443 dda_2_443 -6.041613073085129e1
 u_1_444 COST 1e0
 u_1_444 dth_2_444 4.1756906423784735e-5
 u_1_444 dda_2_444 -6.041613073085129e1
 u_1_445 COST 1e0
 u_1_445 dth_2_445 4.1756906423784735e-5
 u_1_445 dda_2_445 -6.041613073085129e1
 u_1_446 COST 1e0
 u_1_446 dth_2_446 4.1756906423784735e-5
 u_1_446 dda_2_446 -6.041613073085129e1
 u_1_447 COST 1e0
 u_1_447 dth_2_447 4.1756906423784735e-5
 u_1_447 dda_2_447 -6.041613073085129e1
 u_1_448 COST 1e0
 u_1_448 dth_2_448 4.1756906423784735e-5
 u_1_448 dda_2_448 -6.041613073085129e1
 u_1_449 COST 1e0
 u_1_449 dth_2_449 4.1756906423784735e-5
 u_1_449 dda_2_449 -6.041613073085129e1
 u_1_450 COST 1e0
 u_1_450 dth_2_450 4.1756906423784735e-5
 u_1_450 dda_2_450 -6.041613073085129e1
 u_1_451 COST 1e0
 u_1_451 dth_2_451 4.1756906423784735e-5
 u_1_451 dda_2_451 -6.041613073085129e1
 u_1_452 COST 1e0
 u_1_452 dth_2_452 4.1756906423784735e-5
 u_1_452 dda_2_452 -6.041613073085129e1
 u_1_453 COST 1e0
 u_1_453 dth_2_453 4.1756906423784735e-5
 u_1_453 dda_2_453 -6.041613073085129e1
 u_1_454 COST 1e0
 u_1_454 dth_2_454 4.1756906423784735e-5
 u_1_454 dda_2_454 -6.041613073085129e1
 u_1_455 COST 1e0
 u_1_455 dth_2_455 4.1756906423784735e-5
 u_1_455 dda_2_455 -6.041613073085129e1
 u_1_456 COST 1e0
 u_1_456 dth_2_456 4.1756906423784735e-5
 u_1_456 dda_2_456 -6.041613073085129e1
 u_1_457 COST 1e0
 u_1_457 dth_2_457 4.1756906423784735e-5
 u_1_457 dda_2_457 -6.041613073085129e1
 u_1_458 COST 1e0
 u_1_458 dth_2_458 4.1756906423784735e-5
 u_1_458 dda_2_458 -6.041613073085129e1
 u_1_459 COST 1e0
 u_1_459 dth_2_459 4.1756906423784735e-5
 u_1_459 dda_2_459 -6.041613073085129e1
 u_2_1 COST 1e0
 u_2_1 dth_2_1 -4.1756906423784735e-5
 u_2_1 dda_2_1 6.041613073085129e1
 u_2_2 COST 1e0
 u_2_2 dth_2_2 -4.1756906423784735e-5
 u_2_2 dda_2_2 6.041613073085129e1
 u_2_3 COST 1e0
 u_2_3 dth_2_3 -4.1756906423784735e-5
 u_2_3 dda_2_3 6.041613073085129e1
 u_2_4 COST 1e0
 u_2_4 dth_2_4 -4.1756906423784735e-5
 u_2_4 dda_2_4 6.041613073085129e1
 u_2_5 COST 1e0
 u_2_5 dth_2_5 -4.1756906423784735e-5
 u_2_5 dda_2_5 6.041613073085129e1
 u_2_6 COST 1e0
 u_2_6 dth_2_6 -4.1756906423784735e-5
 u_2_6 dda_2_6 6.041613073085129e1
 u_2_7 COST 1e0
 u_2_7 dth_2_7 -4.1756906423784735e-5
 u_2_7 dda_2_7 6.041613073085129e1
 u_2_8 COST 1e0
 u_2_8 dth_2_8 -4.1756906423784735e-5
 u_2_8 dda_2_8 6.041613073085129e1
 u_2_9 COST 1e0
 u_2_9 dth_2_9 -4.1756906423784735e-5
 u_2_9 dda_2_9 6.041613073085129e1
 u_2_10 COST 1e0
 u_2_10 dth_2_10 -4.1756906423784735e-5
 u_2_10 dda_2_10 6.041613073085129e1
 u_2_11 COST 1e0
 u_2_11 dth_2_11 -4.1756906423784735e-5
 u_2_11 dda_2_11 6.041613073085129e1
 u_2_12 COST 1e0
 u_2_12 dth_2_12 -4.1756906423784735e-5
 u_2_12 dda_2_12 6.041613073085129e1
 u_2_13 COST 1e0
 u_2_13 dth_2_13 -4.1756906423784735e-5
 u_2_13 dda_2_13 6.041613073085129e1
 u_2_14 COST 1e0
 u_2_14 dth_2_14 -4.1756906423784735e-5
 u_2_14 dda_2_14 6.041613073085129e1
 u_2_15 COST 1e0
 u_2_15 dth_2_15 -4.1756906423784735e-5
 u_2_15 dda_2_15 6.041613073085129e1
 u_2_16 COST 1e0
 u_2_16 dth_2_16 -4.1756906423784735e-5
 u_2_16 dda_2_16 6.041613073085129e1
 u_2_17 COST 1e0
 u_2_17 dth_2_17 -4.1756906423784735e-5
 u_2_17 dda_2_17 6.041613073085129e1
 u_2_18 COST 1e0
 u_2_18 dth_2_18 -4.1756906423784735e-5
 u_2_18 dda_2_18 6.041613073085129e1
 u_2_19 COST 1e0
 u_2_19 dth_2_19 -4.1756906423784735e-5
 u_2_19 dda_2_19 6.041613073085129e1
 u_2_20 COST 1e0
 u_2_20 dth_2_20 -4.1756906423784735e-5
 u_2_20 dda_2_20 6.041613073085129e1
 u_2_21 COST 1e0
 u_2_21 dth_2_21 -4.1756906423784735e-5
 u_2_21 dda_2_21 6.041613073085129e1
 u_2_22 COST 1e0
 u_2_22 dth_2_22 -4.1756906423784735e-5
 u_2_22 dda_2_22 6.041613073085129e1
 u_2_23 COST 1e0
 u_2_23 dth_2_23 -4.1756906423784735e-5
 u_2_23 dda_2_23 6.041613073085129e1
 u_2_24 COST 1e0
 u_2_24 dth_2_24 -4.1756906423784735e-5
 u_2_24 dda_2_24 6.041613073085129e1
 u_2_25 COST 1e0
 u_2_25 dth_2_25 -4.1756906423784735e-5
 u_2_25 dda_2_25 6.041613073085129e1
 u_2_26 COST 1e0
 u_2_26 dth_2_26 -4.1756906423784735e-5
 u_2_26 dda_2_26 6.041613073085129e1
 u_2_27 COST 1e0
 u_2_27 dth_2_27 -4.1756906423784735e-5
 u_2_27 dda_2_27 6.041613073085129e1
 u_2_28 COST 1e0
 u_2_28 dth_2_28 -4.1756906423784735e-5
 u_2_28 dda_2_28 6.041613073085129e1
 u_2_29 COST 1e0
 u_2_29 dth_2_29 -4.1756906423784735e-5
 u_2_29 dda_2_29 6.041613073085129e1
 u_2_30 COST 1e0
 u_2_30 dth_2_30 -4.1756906423784735e-5
 u_2_30 dda_2_30 6.041613073085129e1
 u_2_31 COST 1e0
 u_2_31 dth_2_31 -4.1756906423784735e-5
 u_2_31 dda_2_31 6.041613073085129e1
 u_2_32 COST 1e0
 u_2_32 dth_2_32 -4.1756906423784735e-5
 u_2_32 dda_2_32 6.041613073085129e1
 u_2_33 COST 1e0
 u_2_33 dth_2_33 -4.1756906423784735e-5
 u_2_33 dda_2_33 6.041613073085129e1
 u_2_34 COST 1e0
 u_2_34 dth_2_34 -4.1756906423784735e-5
 u_2_34 dda_2_34 6.041613073085129e1
 u_2_35 COST 1e0
 u_2_35 dth_2_35 -4.1756906423784735e-5
 u_2_35 dda_2_35 6.041613073085129e1
 u_2_36 COST 1e0
 u_2_36 dth_2_36 -4.1756906423784735e-5
 u_2_36 dda_2_36 6.041613073085129e1
 u_2_37 COST 1e0
 u_2_37 dth_2_37 -4.1756906423784735e-5
 u_2_37 dda_2_37 6.041613073085129e1
 u_2_38 COST 1e0
 u_2_38 dth_2_38 -4.1756906423784735e-5
 u_2_38 dda_2_38 6.041613073085129e1
 u_2_39 COST 1e0
 u_2_39 dth_2_39 -4.1756906423784735e-5
 u_2_39 dda_2_39 6.041613073085129e1
 u_2_40 COST 1e0
 u_2_40 dth_2_40 -4.1756906423784735e-5
 u_2_40 dda_2_40 6.041613073085129e1
 u_2_41 COST 1e0
 u_2_41 dth_2_41 -4.1756906423784735e-5
 u_2_41 dda_2_41 6.041613073085129e1
 u_2_42 COST 1e0
 u_2_42 dth_2_42 -4.1756906423784735e-5
 u_2_42 dda_2_42 6.041613073085129e1
 u_2_43 COST 1e0
 u_2_43 dth_2_43 -4.1756906423784735e-5
 u_2_43 dda_2_43 6.041613073085129e1
 u_2_44 COST 1e0
 u_2_44 dth_2_44 -4.1756906423784735e-5
 u_2_44 dda_2_44 6.041613073085129e1
 u_2_45 COST 1e0
 u_2_45 dth_2_45 -4.1756906423784735e-5
 u_2_45 dda_2_45 6.041613073085129e1
 u_2_46 COST 1e0
 u_2_46 dth_2_46 -4.1756906423784735e-5
 u_2_46 dda_2_46 6.041613073085129e1
 u_2_47 COST 1e0
 u_2_47 dth_2_47 -4.1756906423784735e-5
 u_2_47 dda_2_47 6.041613073085129e1
 u_2_48 COST 1e0
 u_2_48 dth_2_48 -4.1756906423784735e-5
 u_2_48 dda_2_48 6.041613073085129e1
 u_2_49 COST 1e0
 u_2_49 dth_2_49 -4.1756906423784735e-5
 u_2_49 dda_2_49 6.041613073085129e1
 u_2_50 COST 1e0
 u_2_50 dth_2_50 -4.1756906423784735e-5
 u_2_50 dda_2_50 6.041613073085129e1
 u_2_51 COST 1e0
 u_2_51 dth_2_51 -4.1756906423784735e-5
 u_2_51 dda_2_51 6.041613073085129e1
 u_2_52 COST 1e0
 u_2_52 dth_2_52 -4.1756906423784735e-5
 u_2_52 dda_2_52 6.041613073085129e1
 u_2_53 COST 1e0
 u_2_53 dth_2_53 -4.1756906423784735e-5
 u_2_53 dda_2_53 6.041613073085129e1
 u_2_54 COST 1e0
 u_2_54 dth_2_54 -4.1756906423784735e-5
 u_2_54 dda_2_54 6.041613073085129e1
 u_2_55 COST 1e0
 u_2_55 dth_2_55 -4.1756906423784735e-5
 u_2_55 dda_2_55 6.041613073085129e1
 u_2_56 COST 1e0
 u_2_56 dth_2_56 -4.1756906423784735e-5
 u_2_56 dda_2_56 6.041613073085129e1
 u_2_57 COST 1e0
 u_2_57 dth_2_57 -4.1756906423784735e-5
 u_2_57 dda_2_57 6.041613073085129e1
 u_2_58 COST 1e0
 u_2_58 dth_2_58 -4.1756906423784735e-5
 u_2_58 dda_2_58 6.041613073085129e1
 u_2_59 COST 1e0
 u_2_59 dth_2_59 -4.1756906423784735e-5
 u_2_59 dda_2_59 6.041613073085129e1
 u_2_60 COST 1e0
 u_2_60 dth_2_60 -4.1756906423784735e-5
 u_2_60 dda_2_60 6.041613073085129e1
 u_2_61 COST 1e0
 u_2_61 dth_2_61 -4.1756906423784735e-5
 u_2_61 dda_2_61 6.041613073085129e1
 u_2_62 COST 1e0
 u_2_62 dth_2_62 -4.1756906423784735e-5
 u_2_62 dda_2_62 6.041613073085129e1
 u_2_63 COST 1e0
 u_2_63 dth_2_63 -4.1756906423784735e-5
 u_2_63 dda_2_63 6.041613073085129e1
 u_2_64 COST 1e0
 u_2_64 dth_2_64 -4.1756906423784735e-5
 u_2_64 dda_2_64 6.041613073085129e1
 u_2_65 COST 1e0
 u_2_65 dth_2_65 -4.1756906423784735e-5
 u_2_65 dda_2_65 6.041613073085129e1
 u_2_66 COST 1e0
 u_2_66 dth_2_66 -4.1756906423784735e-5
 u_2_66 dda_2_66 6.041613073085129e1
 u_2_67 COST 1e0
 u_2_67 dth_2_67 -4.1756906423784735e-5
 u_2_67 dda_2_67 6.041613073085129e1
 u_2_68 COST 1e0
 u_2_68 dth_2_68 -4.1756906423784735e-5
 u_2_68 dda_2_68 6.041613073085129e1
 u_2_69 COST 1e0
 u_2_69 dth_2_69 -4.1756906423784735e-5
 u_2_69 dda_2_69 6.041613073085129e1
 u_2_70 COST 1e0
 u_2_70 dth_2_70 -4.1756906423784735e-5
 u_2_70 dda_2_70 6.041613073085129e1
 u_2_71 COST 1e0
 u_2_71 dth_2_71 -4.1756906423784735e-5
 u_2_71 dda_2_71 6.041613073085129e1
 u_2_72 COST 1e0
 u_2_72 dth_2_72 -4.1756906423784735e-5
 u_2_72 dda_2_72 6.041613073085129e1
 u_2_73 COST 1e0
 u_2_73 dth_2_73 -4.1756906423784735e-5
 u_2_73 dda_2_73 6.041613073085129e1
 u_2_74 COST 1e0
 u_2_74 dth_2_74 -4.1756906423784735e-5
 u_2_74 dda_2_74 6.041613073085129e1
 u_2_75 COST 1e0
 u_2_75 dth_2_75 -4.1756906423784735e-5
 u_2_75 dda_2_75 6.041613073085129e1
 u_2_76 COST 1e0
 u_2_76 dth_2_76 -4.1756906423784735e-5
 u_2_76 dda_2_76 6.041613073085129e1
 u_2_77 COST 1e0
 u_2_77 dth_2_77 -4.1756906423784735e-5
 u_2_77 dda_2_77 6.041613073085129e1
 u_2_78 COST 1e0
 u_2_78 dth_2_78 -4.1756906423784735e-5
 u_2_78 dda_2_78 6.041613073085129e1
 u_2_79 COST 1e0
 u_2_79 dth_2_79 -4.1756906423784735e-5
 u_2_79 dda_2_79 6.041613073085129e1
 u_2_80 COST 1e0
 u_2_80 dth_2_80 -4.1756906423784735e-5
 u_2_80 dda_2_80 6.041613073085129e1
 u_2_81 COST 1e0
 u_2_81 dth_2_81 -4.1756906423784735e-5
 u_2_81 dda_2_81 6.041613073085129e1
 u_2_82 COST 1e0
 u_2_82 dth_2_82 -4.1756906423784735e-5
 u_2_82 dda_2_82 6.041613073085129e1
 u_2_83 COST 1e0
 u_2_83 dth_2_83 -4.1756906423784735e-5
 u_2_83 dda_2_83 6.041613073085129e1
 u_2_84 COST 1e0
 u_2_84 dth_2_84 -4.1756906423784735e-5
 u_2_84 dda_2_84 6.041613073085129e1
 u_2_85 COST 1e0
 u_2_85 dth_2_85 -4.1756906423784735e-5
 u_2_85 dda_2_85 6.041613073085129e1
 u_2_86 COST 1e0
 u_2_86 dth_2_86 -4.1756906423784735e-5
 u_2_86 dda_2_86 6.041613073085129e1
 u_2_87 COST 1e0
 u_2_87 dth_2_87 -4.1756906423784735e-5
 u_2_87 dda_2_87 6.041613073085129e1
 u_2_88 COST 1e0
 u_2_88 dth_2_88 -4.1756906423784735e-5
 u_2_88 dda_2_88 6.041613073085129e1
 u_2_89 COST 1e0
 u_2_89 dth_2_89 -4.1756906423784735e-5
 u_2_89 dda_2_89 6.041613073085129e1
 u_2_90 COST 1e0
 u_2_90 dth_2_90 -4.1756906423784735e-5
 u_2_90 dda_2_90 6.041613073085129e1
 u_2_91 COST 1e0
 u_2_91 dth_2_91 -4.1756906423784735e-5
 u_2_91 dda_2_91 6.041613073085129e1
 u_2_92 COST 1e0
 u_2_92 dth_2_92 -4.1756906423784735e-5
 u_2_92 dda_2_92 6.041613073085129e1
 u_2_93 COST 1e0
 u_2_93 dth_2_93 -4.1756906423784735e-5
 u_2_93 dda_2_93 6.041613073085129e1
 u_2_94 COST 1e0
 u_2_94 dth_2_94 -4.1756906423784735e-5
 u_2_94 dda_2_94 6.041613073085129e1
 u_2_95 COST 1e0
 u_2_95 dth_2_95 -4.1756906423784735e-5
 u_2_95 dda_2_95 6.041613073085129e1
 u_2_96 COST 1e0
 u_2_96 dth_2_96 -4.1756906423784735e-5
 u_2_96 dda_2_96 6.041613073085129e1
 u_2_97 COST 1e0
 u_2_97 dth_2_97 -4.1756906423784735e-5
 u_2_97 dda_2_97 6.041613073085129e1
 u_2_98 COST 1e0
 u_2_98 dth_2_98 -4.1756906423784735e-5
 u_2_98 dda_2_98 6.041613073085129e1
 u_2_99 COST 1e0
 u_2_99 dth_2_99 -4.1756906423784735e-5
 u_2_99 dda_2_99 6.041613073085129e1
 u_2_100 COST 1e0
 u_2_100 dth_2_100 -4.1756906423784735e-5
 u_2_100 dda_2_100 6.041613073085129e1
 u_2_101 COST 1e0
 u_2_101 dth_2_101 -4.1756906423784735e-5
 u_2_101 dda_2_101 6.041613073085129e1
 u_2_102 COST 1e0
 u_2_102 dth_2_102 -4.1756906423784735e-5
 u_2_102 dda_2_102 6.041613073085129e1
 u_2_103 COST 1e0
 u_2_103 dth_2_103 -4.1756906423784735e-5
 u_2_103 dda_2_103 6.041613073085129e1
 u_2_104 COST 1e0
 u_2_104 dth_2_104 -4.1756906423784735e-5
 u_2_104 dda_2_104 6.041613073085129e1
 u_2_105 COST 1e0
 u_2_105 dth_2_105 -4.1756906423784735e-5
 u_2_105 dda_2_105 6.041613073085129e1
 u_2_106 COST 1e0
 u_2_106 dth_2_106 -4.1756906423784735e-5
 u_2_106 dda_2_106 6.041613073085129e1
 u_2_107 COST 1e0
 u_2_107 dth_2_107 -4.1756906423784735e-5
 u_2_107 dda_2_107 6.041613073085129e1
 u_2_108 COST 1e0
 u_2_108 dth_2_108 -4.1756906423784735e-5
 u_2_108 dda_2_108 6.041613073085129e1
 u_2_109 COST 1e0
 u_2_109 dth_2_109 -4.1756906423784735e-5
 u_2_109 dda_2_109 6.041613073085129e1
 u_2_110 COST 1e0
 u_2_110 dth_2_110 -4.1756906423784735e-5
 u_2_110 dda_2_110 6.041613073085129e1
 u_2_111 COST 1e0
 u_2_111 dth_2_111 -4.1756906423784735e-5
 u_2_111 dda_2_111 6.041613073085129e1
 u_2_112 COST 1e0
 u_2_112 dth_2_112 -4.1756906423784735e-5
 u_2_112 dda_2_112 6.041613073085129e1
 u_2_113 COST 1e0
 u_2_113 dth_2_113 -4.1756906423784735e-5
 u_2_113 dda_2_113 6.041613073085129e1
 u_2_114 COST 1e0
 u_2_114 dth_2_114 -4.1756906423784735e-5
 u_2_114 dda_2_114 6.041613073085129e1
 u_2_115 COST 1e0
 u_2_115 dth_2_115 -4.1756906423784735e-5
 u_2_115 dda_2_115 6.041613073085129e1
 u_2_116 COST 1e0
 u_2_116 dth_2_116 -4.1756906423784735e-5
 u_2_116 dda_2_116 6.041613073085129e1
 u_2_117 COST 1e0
 u_2_117 dth_2_117 -4.1756906423784735e-5
 u_2_117 dda_2_117 6.041613073085129e1
 u_2_118 COST 1e0
 u_2_118 dth_2_118 -4.1756906423784735e-5
 u_2_118 dda_2_118 6.041613073085129e1
 u_2_119 COST 1e0
 u_2_119 dth_2_119 -4.1756906423784735e-5
 u_2_119 dda_2_119 6.041613073085129e1
 u_2_120 COST 1e0
 u_2_120 dth_2_120 -4.1756906423784735e-5
 u_2_120 dda_2_120 6.041613073085129e1
 u_2_121 COST 1e0
 u_2_121 dth_2_121 -4.1756906423784735e-5
 u_2_121 dda_2_121 6.041613073085129e1
 u_2_122 COST 1e0
 u_2_122 dth_2_122 -4.1756906423784735e-5
 u_2_122 dda_2_122 6.041613073085129e1
 u_2_123 COST 1e0
 u_2_123 dth_2_123 -4.1756906423784735e-5
 u_2_123 dda_2_123 6.041613073085129e1
 u_2_124 COST 1e0
 u_2_124 dth_2_124 -4.1756906423784735e-5
 u_2_124 dda_2_124 6.041613073085129e1
 u_2_125 COST 1e0
 u_2_125 dth_2_125 -4.1756906423784735e-5
 u_2_125 dda_2_125 6.041613073085129e1
 u_2_126 COST 1e0
 u_2_126 dth_2_126 -4.1756906423784735e-5
 u_2_126 dda_2_126 6.041613073085129e1
 u_2_127 COST 1e0
 u_2_127 dth_2_127 -4.1756906423784735e-5
 u_2_127 dda_2_127 6.041613073085129e1
 u_2_128 COST 1e0
 u_2_128 dth_2_128 -4.1756906423784735e-5
 u_2_128 dda_2_128 6.041613073085129e1
 u_2_129 COST 1e0
 u_2_129 dth_2_129 -4.1756906423784735e-5
 u_2_129 dda_2_129 6.041613073085129e1
 u_2_130 COST 1e0
 u_2_130 dth_2_130 -4.1756906423784735e-5
 u_2_130 dda_2_130 6.041613073085129e1
 u_2_131 COST 1e0
 u_2_131 dth_2_131 -4.1756906423784735e-5
 u_2_131 dda_2_131 6.041613073085129e1
 u_2_132 COST 1e0
 u_2_132 dth_2_132 -4.1756906423784735e-5
 u_2_132 dda_2_132 6.041613073085129e1
 u_2_133 COST 1e0
 u_2_133 dth_2_133 -4.1756906423784735e-5
 u_2_133 dda_2_133 6.041613073085129e1
 u_2_134 COST 1e0
 u_2_134 dth_2_134 -4.1756906423784735e-5
 u_2_134 dda_2_134 6.041613073085129e1
 u_2_135 COST 1e0
 u_2_135 dth_2_135 -4.1756906423784735e-5
 u_2_135 dda_2_135 6.041613073085129e1
 u_2_136 COST 1e0
 u_2_136 dth_2_136 -4.1756906423784735e-5
 u_2_136 dda_2_136 6.041613073085129e1
 u_2_137 COST 1e0
 u_2_137 dth_2_137 -4.1756906423784735e-5
 u_2_137 dda_2_137 6.041613073085129e1
 u_2_138 COST 1e0
 u_2_138 dth_2_138 -4.1756906423784735e-5
 u_2_138 dda_2_138 6.041613073085129e1
 u_2_139 COST 1e0
 u_2_139 dth_2_139 -4.1756906423784735e-5
 u_2_139 dda_2_139 6.041613073085129e1
 u_2_140 COST 1e0
 u_2_140 dth_2_140 -4.1756906423784735e-5
 u_2_140 dda_2_140 6.041613073085129e1
 u_2_141 COST 1e0
 u_2_141 dth_2_141 -4.1756906423784735e-5
 u_2_141 dda_2_141 6.041613073085129e1
 u_2_142 COST 1e0
 u_2_142 dth_2_142 -4.1756906423784735e-5
 u_2_142 dda_2_142 6.041613073085129e1
 u_2_143 COST 1e0
 u_2_143 dth_2_143 -4.1756906423784735e-5
 u_2_143 dda_2_143 6.041613073085129e1
 u_2_144 COST 1e0
 u_2_144 dth_2_144 -4.1756906423784735e-5
 u_2_144 dda_2_144 6.041613073085129e1
 u_2_145 COST 1e0
 u_2_145 dth_2_145 -4.1756906423784735e-5
 u_2_145 dda_2_145 6.041613073085129e1
 u_2_146 COST 1e0
 u_2_146 dth_2_146 -4.1756906423784735e-5
 u_2_146 dda_2_146 6.041613073085129e1
 u_2_147 COST 1e0
 u_2_147 dth_2_147 -4.1756906423784735e-5
 u_2_147 dda_2_147 6.041613073085129e1
 u_2_148 COST 1e0
 u_2_148 dth_2_148 -4.1756906423784735e-5
 u_2_148 dda_2_148 6.041613073085129e1
 u_2_149 COST 1e0
 u_2_149 dth_2_149 -4.1756906423784735e-5
 u_2_149 dda_2_149 6.041613073085129e1
 u_2_150 COST 1e0
 u_2_150 dth_2_150 -4.1756906423784735e-5
 u_2_150 dda_2_150 6.041613073085129e1
 u_2_151 COST 1e0
 u_2_151 dth_2_151 -4.1756906423784735e-5
 u_2_151 dda_2_151 6.041613073085129e1
 u_2_152 COST 1e0
 u_2_152 dth_2_152 -4.1756906423784735e-5
 u_2_152 dda_2_152 6.041613073085129e1
 u_2_153 COST 1e0
 u_2_153 dth_2_153 -4.1756906423784735e-5
 u_2_153 dda_2_153 6.041613073085129e1
 u_2_154 COST 1e0
 u_2_154 dth_2_154 -4.1756906423784735e-5
 u_2_154 dda_2_154 6.041613073085129e1
 u_2_155 COST 1e0
 u_2_155 dth_2_155 -4.1756906423784735e-5
 u_2_155 dda_2_155 6.041613073085129e1
 u_2_156 COST 1e0
 u_2_156 dth_2_156 -4.1756906423784735e-5
 u_2_156 dda_2_156 6.041613073085129e1
 u_2_157 COST 1e0
 u_2_157 dth_2_157 -4.1756906423784735e-5
 u_2_157 dda_2_157 6.041613073085129e1
 u_2_158 COST 1e0
 u_2_158 dth_2_158 -4.1756906423784735e-5
 u_2_158 dda_2_158 6.041613073085129e1
 u_2_159 COST 1e0
 u_2_159 dth_2_159 -4.1756906423784735e-5
 u_2_159 dda_2_159 6.041613073085129e1
 u_2_160 COST 1e0
 u_2_160 dth_2_160 -4.1756906423784735e-5
 u_2_160 dda_2_160 6.041613073085129e1
 u_2_161 COST 1e0
 u_2_161 dth_2_161 -4.1756906423784735e-5
 u_2_161 dda_2_161 6.041613073085129e1
 u_2_162 COST 1e0
 u_2_162 dth_2_162 -4.1756906423784735e-5
 u_2_162 dda_2_162 6.041613073085129e1
 u_2_163 COST 1e0
 u_2_163 dth_2_163 -4.1756906423784735e-5
 u_2_163 dda_2_163 6.041613073085129e1
 u_2_164 COST 1e0
 u_2_164 dth_2_164 -4.1756906423784735e-5
 u_2_164 dda_2_164 6.041613073085129e1
 u_2_165 COST 1e0
 u_2_165 dth_2_165 -4.1756906423784735e-5
 u_2_165 dda_2_165 6.041613073085129e1
 u_2_166 COST 1e0
 u_2_166 dth_2_166 -4.1756906423784735e-5
 u_2_166 dda_2_166 6.041613073085129e1
 u_2_167 COST 1e0
 u_2_167 dth_2_167 -4.1756906423784735e-5
 u_2_167 dda_2_167 6.041613073085129e1
 u_2_168 COST 1e0
 u_2_168 dth_2_168 -4.1756906423784735e-5
 u_2_168 dda_2_168 6.041613073085129e1
 u_2_169 COST 1e0
 u_2_169 dth_2_169 -4.1756906423784735e-5
 u_2_169 dda_2_169 6.041613073085129e1
 u_2_170 COST 1e0
 u_2_170 dth_2_170 -4.1756906423784735e-5
 u_2_170 dda_2_170 6.041613073085129e1
 u_2_171 COST 1e0
 u_2_171 dth_2_171 -4.1756906423784735e-5
 u_2_171 dda_2_171 6.041613073085129e1
 u_2_172 COST 1e0
 u_2_172 dth_2_172 -4.1756906423784735e-5
 u_2_172 dda_2_172 6.041613073085129e1
 u_2_173 COST 1e0
 u_2_173 dth_2_173 -4.1756906423784735e-5
 u_2_173 dda_2_173 6.041613073085129e1
 u_2_174 COST 1e0
 u_2_174 dth_2_174 -4.1756906423784735e-5
 u_2_174 dda_2_174 6.041613073085129e1
 u_2_175 COST 1e0
 u_2_175 dth_2_175 -4.1756906423784735e-5
 u_2_175 dda_2_175 6.041613073085129e1
 u_2_176 COST 1e0
 u_2_176 dth_2_176 -4.1756906423784735e-5
 u_2_176 dda_2_176 6.041613073085129e1
 u_2_177 COST 1e0
 u_2_177 dth_2_177 -4.1756906423784735e-5
 u_2_177 dda_2_177 6.041613073085129e1
 u_2_178 COST 1e0
 u_2_178 dth_2_178 -4.1756906423784735e-5
 u_2_178 dda_2_178 6.041613073085129e1
 u_2_179 COST 1e0
 u_2_179 dth_2_179 -4.1756906423784735e-5
 u_2_179 dda_2_179 6.041613073085129e1
 u_2_180 COST 1e0
 u_2_180 dth_2_180 -4.1756906423784735e-5
 u_2_180 dda_2_180 6.041613073085129e1
 u_2_181 COST 1e0
 u_2_181 dth_2_181 -4.1756906423784735e-5
 u_2_181 dda_2_181 6.041613073085129e1
 u_2_182 COST 1e0
 u_2_182 dth_2_182 -4.1756906423784735e-5
 u_2_182 dda_2_182 6.041613073085129e1
 u_2_183 COST 1e0
 u_2_183 dth_2_183 -4.1756906423784735e-5
 u_2_183 dda_2_183 6.041613073085129e1
 u_2_184 COST 1e0
 u_2_184 dth_2_184 -4.1756906423784735e-5
 u_2_184 dda_2_184 6.041613073085129e1
 u_2_185 COST 1e0
 u_2_185 dth_2_185 -4.1756906423784735e-5
 u_2_185 dda_2_185 6.041613073085129e1
 u_2_186 COST 1e0
 u_2_186 dth_2_186 -4.1756906423784735e-5
 u_2_186 dda_2_186 6.041613073085129e1
 u_2_187 COST 1e0
 u_2_187 dth_2_187 -4.1756906423784735e-5
 u_2_187 dda_2_187 6.041613073085129e1
 u_2_188 COST 1e0
 u_2_188 dth_2_188 -4.1756906423784735e-5
 u_2_188 dda_2_188 6.041613073085129e1
 u_2_189 COST 1e0
 u_2_189 dth_2_189 -4.1756906423784735e-5
 u_2_189 dda_2_189 6.041613073085129e1
 u_2_190 COST 1e0
 u_2_190 dth_2_190 -4.1756906423784735e-5
 u_2_190 dda_2_190 6.041613073085129e1
 u_2_191 COST 1e0
 u_2_191 dth_2_191 -4.1756906423784735e-5
 u_2_191 dda_2_191 6.041613073085129e1
 u_2_192 COST 1e0
 u_2_192 dth_2_192 -4.1756906423784735e-5
 u_2_192 dda_2_192 6.041613073085129e1
 u_2_193 COST 1e0
 u_2_193 dth_2_193 -4.1756906423784735e-5
 u_2_193 dda_2_193 6.041613073085129e1
 u_2_194 COST 1e0
 u_2_194 dth_2_194 -4.1756906423784735e-5
 u_2_194 dda_2_194 6.041613073085129e1
 u_2_195 COST 1e0
 u_2_195 dth_2_195 -4.1756906423784735e-5
 u_2_195 dda_2_195 6.041613073085129e1
 u_2_196 COST 1e0
 u_2_196 dth_2_196 -4.1756906423784735e-5
 u_2_196 dda_2_196 6.041613073085129e1
 u_2_197 COST 1e0
 u_2_197 dth_2_197 -4.1756906423784735e-5
 u_2_197 dda_2_197 6.041613073085129e1
 u_2_198 COST 1e0
 u_2_198 dth_2_198 -4.1756906423784735e-5
 u_2_198 dda_2_198 6.041613073085129e1
 u_2_199 COST 1e0
 u_2_199 dth_2_199 -4.1756906423784735e-5
 u_2_199 dda_2_199 6.041613073085129e1
 u_2_200 COST 1e0
 u_2_200 dth_2_200 -4.1756906423784735e-5
 u_2_200 dda_2_200 6.041613073085129e1
 u_2_201 COST 1e0
 u_2_201 dth_2_201 -4.1756906423784735e-5
 u_2_201 dda_2_201 6.041613073085129e1
 u_2_202 COST 1e0
 u_2_202 dth_2_202 -4.1756906423784735e-5
 u_2_202 dda_2_202 6.041613073085129e1
 u_2_203 COST 1e0
 u_2_203 dth_2_203 -4.1756906423784735e-5
 u_2_203 dda_2_203 6.041613073085129e1
 u_2_204 COST 1e0
 u_2_204 dth_2_204 -4.1756906423784735e-5
 u_2_204 dda_2_204 6.041613073085129e1
 u_2_205 COST 1e0
 u_2_205 dth_2_205 -4.1756906423784735e-5
 u_2_205 dda_2_205 6.041613073085129e1
 u_2_206 COST 1e0
 u_2_206 dth_2_206 -4.1756906423784735e-5
 u_2_206 dda_2_206 6.041613073085129e1
 u_2_207 COST 1e0
 u_2_207 dth_2_207 -4.1756906423784735e-5
 u_2_207 dda_2_207 6.041613073085129e1
 u_2_208 COST 1e0
 u_2_208 dth_2_208 -4.1756906423784735e-5
 u_2_208 dda_2_208 6.041613073085129e1
 u_2_209 COST 1e0
 u_2_209 dth_2_209 -4.1756906423784735e-5
 u_2_209 dda_2_209 6.041613073085129e1
 u_2_210 COST 1e0
 u_2_210 dth_2_210 -4.1756906423784735e-5
 u_2_210 dda_2_210 6.041613073085129e1
 u_2_211 COST 1e0
 u_2_211 dth_2_211 -4.1756906423784735e-5
 u_2_211 dda_2_211 6.041613073085129e1
 u_2_212 COST 1e0
 u_2_212 dth_2_212 -4.1756906423784735e-5
 u_2_212 dda_2_212 6.041613073085129e1
 u_2_213 COST 1e0
 u_2_213 dth_2_213 -4.1756906423784735e-5
 u_2_213 dda_2_213 6.041613073085129e1
 u_2_214 COST 1e0
 u_2_214 dth_2_214 -4.1756906423784735e-5
 u_2_214 dda_2_214 6.041613073085129e1
 u_2_215 COST 1e0
 u_2_215 dth_2_215 -4.1756906423784735e-5
 u_2_215 dda_2_215 6.041613073085129e1
 u_2_216 COST 1e0
 u_2_216 dth_2_216 -4.1756906423784735e-5
 u_2_216 dda_2_216 6.041613073085129e1
 u_2_217 COST 1e0
 u_2_217 dth_2_217 -4.1756906423784735e-5
 u_2_217 dda_2_217 6.041613073085129e1
 u_2_218 COST 1e0
 u_2_218 dth_2_218 -4.1756906423784735e-5
 u_2_218 dda_2_218 6.041613073085129e1
 u_2_219 COST 1e0
 u_2_219 dth_2_219 -4.1756906423784735e-5
 u_2_219 dda_2_219 6.041613073085129e1
 u_2_220 COST 1e0
 u_2_220 dth_2_220 -4.1756906423784735e-5
 u_2_220 dda_2_220 6.041613073085129e1
 u_2_221 COST 1e0
 u_2_221 dth_2_221 -4.1756906423784735e-5
 u_2_221 dda_2_221 6.041613073085129e1
 u_2_222 COST 1e0
 u_2_222 dth_2_222 -4.1756906423784735e-5
 u_2_222 dda_2_222 6.041613073085129e1
 u_2_223 COST 1e0
 u_2_223 dth_2_223 -4.1756906423784735e-5
 u_2_223 dda_2_223 6.041613073085129e1
 u_2_224 COST 1e0
 u_2_224 dth_2_224 -4.1756906423784735e-5
 u_2_224 dda_2_224 6.041613073085129e1
 u_2_225 COST 1e0
 u_2_225 dth_2_225 -4.1756906423784735e-5
 u_2_225 dda_2_225 6.041613073085129e1
 u_2_226 COST 1e0
 u_2_226 dth_2_226 -4.1756906423784735e-5
 u_2_226 dda_2_226 6.041613073085129e1
 u_2_227 COST 1e0
 u_2_227 dth_2_227 -4.1756906423784735e-5
 u_2_227 dda_2_227 6.041613073085129e1
 u_2_228 COST 1e0
 u_2_228 dth_2_228 -4.1756906423784735e-5
 u_2_228 dda_2_228 6.041613073085129e1
 u_2_229 COST 1e0
 u_2_229 dth_2_229 -4.1756906423784735e-5
 u_2_229 dda_2_229 6.041613073085129e1
 u_2_230 COST 1e0
 u_2_230 dth_2_230 -4.1756906423784735e-5
 u_2_230 dda_2_230 6.041613073085129e1
 u_2_231 COST 1e0
 u_2_231 dth_2_231 -4.1756906423784735e-5
 u_2_231 dda_2_231 6.041613073085129e1
 u_2_232 COST 1e0
 u_2_232 dth_2_232 -4.1756906423784735e-5
 u_2_232 dda_2_232 6.041613073085129e1
 u_2_233 COST 1e0
 u_2_233 dth_2_233 -4.1756906423784735e-5
 u_2_233 dda_2_233 6.041613073085129e1
 u_2_234 COST 1e0
 u_2_234 dth_2_234 -4.1756906423784735e-5
 u_2_234 dda_2_234 6.041613073085129e1
 u_2_235 COST 1e0
 u_2_235 dth_2_235 -4.1756906423784735e-5
 u_2_235 dda_2_235 6.041613073085129e1
 u_2_236 COST 1e0
 u_2_236 dth_2_236 -4.1756906423784735e-5
 u_2_236 dda_2_236 6.041613073085129e1
 u_2_237 COST 1e0
 u_2_237 dth_2_237 -4.1756906423784735e-5
 u_2_237 dda_2_237 6.041613073085129e1
 u_2_238 COST 1e0
 u_2_238 dth_2_238 -4.1756906423784735e-5
 u_2_238 dda_2_238 6.041613073085129e1
 u_2_239 COST 1e0
 u_2_239 dth_2_239 -4.1756906423784735e-5
 u_2_239 dda_2_239 6.041613073085129e1
 u_2_240 COST 1e0
 u_2_240 dth_2_240 -4.1756906423784735e-5
 u_2_240 dda_2_240 6.041613073085129e1
 u_2_241 COST 1e0
 u_2_241 dth_2_241 -4.1756906423784735e-5
 u_2_241 dda_2_241 6.041613073085129e1
 u_2_242 COST 1e0
 u_2_242 dth_2_242 -4.1756906423784735e-5
 u_2_242 dda_2_242 6.041613073085129e1
 u_2_243 COST 1e0
 u_2_243 dth_2_243 -4.1756906423784735e-5
 u_2_243 dda_2_243 6.041613073085129e1
 u_2_244 COST 1e0
 u_2_244 dth_2_244 -4.1756906423784735e-5
 u_2_244 dda_2_244 6.041613073085129e1
 u_2_245 COST 1e0
 u_2_245 dth_2_245 -4.1756906423784735e-5
 u_2_245 dda_2_245 6.041613073085129e1
 u_2_246 COST 1e0
 u_2_246 dth_2_246 -4.1756906423784735e-5
 u_2_246 dda_2_246 6.041613073085129e1
 u_2_247 COST 1e0
 u_2_247 dth_2_247 -4.1756906423784735e-5
 u_2_247 dda_2_247 6.041613073085129e1
 u_2_248 COST 1e0
 u_2_248 dth_2_248 -4.1756906423784735e-5
 u_2_248 dda_2_248 6.041613073085129e1
 u_2_249 COST 1e0
 u_2_249 dth_2_249 -4.1756906423784735e-5
 u_2_249 dda_2_249 6.041613073085129e1
 u_2_250 COST 1e0
 u_2_250 dth_2_250 -4.1756906423784735e-5
 u_2_250 dda_2_250 6.041613073085129e1
 u_2_251 COST 1e0
 u_2_251 dth_2_251 -4.1756906423784735e-5
 u_2_251 dda_2_251 6.041613073085129e1
 u_2_252 COST 1e0
 u_2_252 dth_2_252 -4.1756906423784735e-5
 u_2_252 dda_2_252 6.041613073085129e1
 u_2_253 COST 1e0
 u_2_253 dth_2_253 -4.1756906423784735e-5
 u_2_253 dda_2_253 6.041613073085129e1
 u_2_254 COST 1e0
 u_2_254 dth_2_254 -4.1756906423784735e-5
 u_2_254 dda_2_254 6.041613073085129e1
 u_2_255 COST 1e0
 u_2_255 dth_2_255 -4.1756906423784735e-5
 u_2_255 dda_2_255 6.041613073085129e1
 u_2_256 COST 1e0
 u_2_256 dth_2_256 -4.1756906423784735e-5
 u_2_256 dda_2_256 6.041613073085129e1
 u_2_257 COST 1e0
 u_2_257 dth_2_257 -4.1756906423784735e-5
 u_2_257 dda_2_257 6.041613073085129e1
 u_2_258 COST 1e0
 u_2_258 dth_2_258 -4.1756906423784735e-5
 u_2_258 dda_2_258 6.041613073085129e1
 u_2_259 COST 1e0
 u_2_259 dth_2_259 -4.1756906423784735e-5
 u_2_259 dda_2_259 6.041613073085129e1
 u_2_260 COST 1e0
 u_2_260 dth_2_260 -4.1756906423784735e-5
 u_2_260 dda_2_260 6.041613073085129e1
 u_2_261 COST 1e0
 u_2_261 dth_2_261 -4.1756906423784735e-5
 u_2_261 dda_2_261 6.041613073085129e1
 u_2_262 COST 1e0
 u_2_262 dth_2_262 -4.1756906423784735e-5
 u_2_262 dda_2_262 6.041613073085129e1
 u_2_263 COST 1e0
 u_2_263 dth_2_263 -4.1756906423784735e-5
 u_2_263 dda_2_263 6.041613073085129e1
 u_2_264 COST 1e0
 u_2_264 dth_2_264 -4.1756906423784735e-5
 u_2_264 dda_2_264 6.041613073085129e1
 u_2_265 COST 1e0
 u_2_265 dth_2_265 -4.1756906423784735e-5
 u_2_265 dda_2_265 6.041613073085129e1
 u_2_266 COST 1e0
 u_2_266 dth_2_266 -4.1756906423784735e-5
 u_2_266 dda_2_266 6.041613073085129e1
 u_2_267 COST 1e0
 u_2_267 dth_2_267 -4.1756906423784735e-5
 u_2_267 dda_2_267 6.041613073085129e1
 u_2_268 COST 1e0
 u_2_268 dth_2_268 -4.1756906423784735e-5
 u_2_268 dda_2_268 6.041613073085129e1
 u_2_269 COST 1e0
 u_2_269 dth_2_269 -4.1756906423784735e-5
 u_2_269 dda_2_269 6.041613073085129e1
 u_2_270 COST 1e0
 u_2_270 dth_2_270 -4.1756906423784735e-5
 u_2_270 dda_2_270 6.041613073085129e1
 u_2_271 COST 1e0
 u_2_271 dth_2_271 -4.1756906423784735e-5
 u_2_271 dda_2_271 6.041613073085129e1
 u_2_272 COST 1e0
 u_2_272 dth_2_272 -4.1756906423784735e-5
 u_2_272 dda_2_272 6.041613073085129e1
 u_2_273 COST 1e0
 u_2_273 dth_2_273 -4.1756906423784735e-5
 u_2_273 dda_2_273 6.041613073085129e1
 u_2_274 COST 1e0
 u_2_274 dth_2_274 -4.1756906423784735e-5
 u_2_274 dda_2_274 6.041613073085129e1
 u_2_275 COST 1e0
 u_2_275 dth_2_275 -4.1756906423784735e-5
 u_2_275 dda_2_275 6.041613073085129e1
 u_2_276 COST 1e0
 u_2_276 dth_2_276 -4.1756906423784735e-5
 u_2_276 dda_2_276 6.041613073085129e1
 u_2_277 COST 1e0
 u_2_277 dth_2_277 -4.1756906423784735e-5
 u_2_277 dda_2_277 6.041613073085129e1
 u_2_278 COST 1e0
 u_2_278 dth_2_278 -4.1756906423784735e-5
 u_2_278 dda_2_278 6.041613073085129e1
 u_2_279 COST 1e0
 u_2_279 dth_2_279 -4.1756906423784735e-5
 u_2_279 dda_2_279 6.041613073085129e1
 u_2_280 COST 1e0
 u_2_280 dth_2_280 -4.1756906423784735e-5
 u_2_280 dda_2_280 6.041613073085129e1
 u_2_281 COST 1e0
 u_2_281 dth_2_281 -4.1756906423784735e-5
 u_2_281 dda_2_281 6.041613073085129e1
 u_2_282 COST 1e0
 u_2_282 dth_2_282 -4.1756906423784735e-5
 u_2_282 dda_2_282 6.041613073085129e1
 u_2_283 COST 1e0
 u_2_283 dth_2_283 -4.1756906423784735e-5
 u_2_283 dda_2_283 6.041613073085129e1
 u_2_284 COST 1e0
 u_2_284 dth_2_284 -4.1756906423784735e-5
 u_2_284 dda_2_284 6.041613073085129e1
 u_2_285 COST 1e0
 u_2_285 dth_2_285 -4.1756906423784735e-5
 u_2_285 dda_2_285 6.041613073085129e1
 u_2_286 COST 1e0
 u_2_286 dth_2_286 -4.1756906423784735e-5
 u_2_286 dda_2_286 6.041613073085129e1
 u_2_287 COST 1e0
 u_2_287 dth_2_287 -4.1756906423784735e-5
 u_2_287 dda_2_287 6.041613073085129e1
 u_2_288 COST 1e0
 u_2_288 dth_2_288 -4.1756906423784735e-5
 u_2_288 dda_2_288 6.041613073085129e1
 u_2_289 COST 1e0
 u_2_289 dth_2_289 -4.1756906423784735e-5
 u_2_289 dda_2_289 6.041613073085129e1
 u_2_290 COST 1e0
 u_2_290 dth_2_290 -4.1756906423784735e-5
 u_2_290 dda_2_290 6.041613073085129e1
 u_2_291 COST 1e0
 u_2_291 dth_2_291 -4.1756906423784735e-5
 u_2_291 dda_2_291 6.041613073085129e1
 u_2_292 COST 1e0
 u_2_292 dth_2_292 -4.1756906423784735e-5
 u_2_292 dda_2_292 6.041613073085129e1
 u_2_293 COST 1e0
 u_2_293 dth_2_293 -4.1756906423784735e-5
 u_2_293 dda_2_293 6.041613073085129e1
 u_2_294 COST 1e0
 u_2_294 dth_2_294 -4.1756906423784735e-5
 u_2_294 dda_2_294 6.041613073085129e1
 u_2_295 COST 1e0
 u_2_295 dth_2_295 -4.1756906423784735e-5
 u_2_295 dda_2_295 6.041613073085129e1
 u_2_296 COST 1e0
 u_2_296 dth_2_296 -4.1756906423784735e-5
 u_2_296 dda_2_296 6.041613073085129e1
 u_2_297 COST 1e0
 u_2_297 dth_2_297 -4.1756906423784735e-5
 u_2_297 dda_2_297 6.041613073085129e1
 u_2_298 COST 1e0
 u_2_298 dth_2_298 -4.1756906423784735e-5
 u_2_298 dda_2_298 6.041613073085129e1
 u_2_299 COST 1e0
 u_2_299 dth_2_299 -4.1756906423784735e-5
 u_2_299 dda_2_299 6.041613073085129e1
 u_2_300 COST 1e0
 u_2_300 dth_2_300 -4.1756906423784735e-5
 u_2_300 dda_2_300 6.041613073085129e1
 u_2_301 COST 1e0
 u_2_301 dth_2_301 -4.1756906423784735e-5
 u_2_301 dda_2_301 6.041613073085129e1
 u_2_302 COST 1e0
 u_2_302 dth_2_302 -4.1756906423784735e-5
 u_2_302 dda_2_302 6.041613073085129e1
 u_2_303 COST 1e0
 u_2_303 dth_2_303 -4.1756906423784735e-5
 u_2_303 dda_2_303 6.041613073085129e1
 u_2_304 COST 1e0
 u_2_304 dth_2_304 -4.1756906423784735e-5
 u_2_304 dda_2_304 6.041613073085129e1
 u_2_305 COST 1e0
 u_2_305 dth_2_305 -4.1756906423784735e-5
 u_2_305 dda_2_305 6.041613073085129e1
 u_2_306 COST 1e0
 u_2_306 dth_2_306 -4.1756906423784735e-5
 u_2_306 dda_2_306 6.041613073085129e1
 u_2_307 COST 1e0
 u_2_307 dth_2_307 -4.1756906423784735e-5
 u_2_307 dda_2_307 6.041613073085129e1
 u_2_308 COST 1e0
 u_2_308 dth_2_308 -4.1756906423784735e-5
 u_2_308 dda_2_308 6.041613073085129e1
 u_2_309 COST 1e0
 u_2_309 dth_2_309 -4.1756906423784735e-5
 u_2_309 dda_2_309 6.041613073085129e1
 u_2_310 COST 1e0
 u_2_310 dth_2_310 -4.1756906423784735e-5
 u_2_310 dda_2_310 6.041613073085129e1
 u_2_311 COST 1e0
 u_2_311 dth_2_311 -4.1756906423784735e-5
 u_2_311 dda_2_311 6.041613073085129e1
 u_2_312 COST 1e0
 u_2_312 dth_2_312 -4.1756906423784735e-5
 u_2_312 dda_2_312 6.041613073085129e1
 u_2_313 COST 1e0
 u_2_313 dth_2_313 -4.1756906423784735e-5
 u_2_313 dda_2_313 6.041613073085129e1
 u_2_314 COST 1e0
 u_2_314 dth_2_314 -4.1756906423784735e-5
 u_2_314 dda_2_314 6.041613073085129e1
 u_2_315 COST 1e0
 u_2_315 dth_2_315 -4.1756906423784735e-5
 u_2_315 dda_2_315 6.041613073085129e1
 u_2_316 COST 1e0
 u_2_316 dth_2_316 -4.1756906423784735e-5
 u_2_316 dda_2_316 6.041613073085129e1
 u_2_317 COST 1e0
 u_2_317 dth_2_317 -4.1756906423784735e-5
 u_2_317 dda_2_317 6.041613073085129e1
 u_2_318 COST 1e0
 u_2_318 dth_2_318 -4.1756906423784735e-5
 u_2_318 dda_2_318 6.041613073085129e1
 u_2_319 COST 1e0
 u_2_319 dth_2_319 -4.1756906423784735e-5
 u_2_319 dda_2_319 6.041613073085129e1
 u_2_320 COST 1e0
 u_2_320 dth_2_320 -4.1756906423784735e-5
 u_2_320 dda_2_320 6.041613073085129e1
 u_2_321 COST 1e0
 u_2_321 dth_2_321 -4.1756906423784735e-5
 u_2_321 dda_2_321 6.041613073085129e1
 u_2_322 COST 1e0
 u_2_322 dth_2_322 -4.1756906423784735e-5
 u_2_322 dda_2_322 6.041613073085129e1
 u_2_323 COST 1e0
 u_2_323 dth_2_323 -4.1756906423784735e-5
 u_2_323 dda_2_323 6.041613073085129e1
 u_2_324 COST 1e0
 u_2_324 dth_2_324 -4.1756906423784735e-5
 u_2_324 dda_2_324 6.041613073085129e1
 u_2_325 COST 1e0
 u_2_325 dth_2_325 -4.1756906423784735e-5
 u_2_325 dda_2_325 6.041613073085129e1
 u_2_326 COST 1e0
 u_2_326 dth_2_326 -4.1756906423784735e-5
 u_2_326 dda_2_326 6.041613073085129e1
 u_2_327 COST 1e0
 u_2_327 dth_2_327 -4.1756906423784735e-5
 u_2_327 dda_2_327 6.041613073085129e1
 u_2_328 COST 1e0
 u_2_328 dth_2_328 -4.1756906423784735e-5
 u_2_328 dda_2_328 6.041613073085129e1
 u_2_329 COST 1e0
 u_2_329 dth_2_329 -4.1756906423784735e-5
 u_2_329 dda_2_329 6.041613073085129e1
 u_2_330 COST 1e0
 u_2_330 dth_2_330 -4.1756906423784735e-5
 u_2_330 dda_2_330 6.041613073085129e1
 u_2_331 COST 1e0
 u_2_331 dth_2_331 -4.1756906423784735e-5
 u_2_331 dda_2_331 6.041613073085129e1
 u_2_332 COST 1e0
 u_2_332 dth_2_332 -4.1756906423784735e-5
 u_2_332 dda_2_332 6.041613073085129e1
 u_2_333 COST 1e0
 u_2_333 dth_2_333 -4.1756906423784735e-5
 u_2_333 dda_2_333 6.041613073085129e1
 u_2_334 COST 1e0
 u_2_334 dth_2_334 -4.1756906423784735e-5
 u_2_334 dda_2_334 6.041613073085129e1
 u_2_335 COST 1e0
 u_2_335 dth_2_335 -4.1756906423784735e-5
 u_2_335 dda_2_335 6.041613073085129e1
 u_2_336 COST 1e0
 u_2_336 dth_2_336 -4.1756906423784735e-5
 u_2_336 dda_2_336 6.041613073085129e1
 u_2_337 COST 1e0
 u_2_337 dth_2_337 -4.1756906423784735e-5
 u_2_337 dda_2_337 6.041613073085129e1
 u_2_338 COST 1e0
 u_2_338 dth_2_338 -4.1756906423784735e-5
 u_2_338 dda_2_338 6.041613073085129e1
 u_2_339 COST 1e0
 u_2_339 dth_2_339 -4.1756906423784735e-5
 u_2_339 dda_2_339 6.041613073085129e1
 u_2_340 COST 1e0
 u_2_340 dth_2_340 -4.1756906423784735e-5
 u_2_340 dda_2_340 6.041613073085129e1
 u_2_341 COST 1e0
 u_2_341 dth_2_341 -4.1756906423784735e-5
 u_2_341 dda_2_341 6.041613073085129e1
 u_2_342 COST 1e0
 u_2_342 dth_2_342 -4.1756906423784735e-5
 u_2_342 dda_2_342 6.041613073085129e1
 u_2_343 COST 1e0
 u_2_343 dth_2_343 -4.1756906423784735e-5
 u_2_343 dda_2_343 6.041613073085129e1
 u_2_344 COST 1e0
 u_2_344 dth_2_344 -4.1756906423784735e-5
 u_2_344 dda_2_344 6.041613073085129e1
 u_2_345 COST 1e0
 u_2_345 dth_2_345 -4.1756906423784735e-5
 u_2_345 dda_2_345 6.041613073085129e1
 u_2_346 COST 1e0
 u_2_346 dth_2_346 -4.1756906423784735e-5
 u_2_346 dda_2_346 6.041613073085129e1
 u_2_347 COST 1e0
 u_2_347 dth_2_347 -4.1756906423784735e-5
 u_2_347 dda_2_347 6.041613073085129e1
 u_2_348 COST 1e0
 u_2_348 dth_2_348 -4.1756906423784735e-5
 u_2_348 dda_2_348 6.041613073085129e1
 u_2_349 COST 1e0
 u_2_349 dth_2_349 -4.1756906423784735e-5
 u_2_349 dda_2_349 6.041613073085129e1
 u_2_350 COST 1e0
 u_2_350 dth_2_350 -4.1756906423784735e-5
 u_2_350 dda_2_350 6.041613073085129e1
 u_2_351 COST 1e0
 u_2_351 dth_2_351 -4.1756906423784735e-5
 u_2_351 dda_2_351 6.041613073085129e1
 u_2_352 COST 1e0
 u_2_352 dth_2_352 -4.1756906423784735e-5
 u_2_352 dda_2_352 6.041613073085129e1
 u_2_353 COST 1e0
 u_2_353 dth_2_353 -4.1756906423784735e-5
 u_2_353 dda_2_353 6.041613073085129e1
 u_2_354 COST 1e0
 u_2_354 dth_2_354 -4.1756906423784735e-5
 u_2_354 dda_2_354 6.041613073085129e1
 u_2_355 COST 1e0
 u_2_355 dth_2_355 -4.1756906423784735e-5
 u_2_355 dda_2_355 6.041613073085129e1
 u_2_356 COST 1e0
 u_2_356 dth_2_356 -4.1756906423784735e-5
 u_2_356 dda_2_356 6.041613073085129e1
 u_2_357 COST 1e0
 u_2_357 dth_2_357 -4.1756906423784735e-5
 u_2_357 dda_2_357 6.041613073085129e1
 u_2_358 COST 1e0
 u_2_358 dth_2_358 -4.1756906423784735e-5
 u_2_358 dda_2_358 6.041613073085129e1
 u_2_359 COST 1e0
 u_2_359 dth_2_359 -4.1756906423784735e-5
 u_2_359 dda_2_359 6.041613073085129e1
 u_2_360 COST 1e0
 u_2_360 dth_2_360 -4.1756906423784735e-5
 u_2_360 dda_2_360 6.041613073085129e1
 u_2_361 COST 1e0
 u_2_361 dth_2_361 -4.1756906423784735e-5
 u_2_361 dda_2_361 6.041613073085129e1
 u_2_362 COST 1e0
 u_2_362 dth_2_362 -4.1756906423784735e-5
 u_2_362 dda_2_362 6.041613073085129e1
 u_2_363 COST 1e0
 u_2_363 dth_2_363 -4.1756906423784735e-5
 u_2_363 dda_2_363 6.041613073085129e1
 u_2_364 COST 1e0
 u_2_364 dth_2_364 -4.1756906423784735e-5
 u_2_364 dda_2_364 6.041613073085129e1
 u_2_365 COST 1e0
 u_2_365 dth_2_365 -4.1756906423784735e-5
 u_2_365 dda_2_365 6.041613073085129e1
 u_2_366 COST 1e0
 u_2_366 dth_2_366 -4.1756906423784735e-5
 u_2_366 dda_2_366 6.041613073085129e1
 u_2_367 COST 1e0
 u_2_367 dth_2_367 -4.1756906423784735e-5
 u_2_367 dda_2_367 6.041613073085129e1
 u_2_368 COST 1e0
 u_2_368 dth_2_368 -4.1756906423784735e-5
 u_2_368 dda_2_368 6.041613073085129e1
 u_2_369 COST 1e0
 u_2_369 dth_2_369 -4.1756906423784735e-5
 u_2_369 dda_2_369 6.041613073085129e1
 u_2_370 COST 1e0
 u_2_370 dth_2_370 -4.1756906423784735e-5
 u_2_370 dda_2_370 6.041613073085129e1
 u_2_371 COST 1e0
 u_2_371 dth_2_371 -4.1756906423784735e-5
 u_2_371 dda_2_371 6.041613073085129e1
 u_2_372 COST 1e0
 u_2_372 dth_2_372 -4.1756906423784735e-5
 u_2_372 dda_2_372 6.041613073085129e1
 u_2_373 COST 1e0
 u_2_373 dth_2_373 -4.1756906423784735e-5
 u_2_373 dda_2_373 6.041613073085129e1
 u_2_374 COST 1e0
 u_2_374 dth_2_374 -4.1756906423784735e-5
 u_2_374 dda_2_374 6.041613073085129e1
 u_2_375 COST 1e0
 u_2_375 dth_2_375 -4.1756906423784735e-5
 u_2_375 dda_2_375 6.041613073085129e1
 u_2_376 COST 1e0
 u_2_376 dth_2_376 -4.1756906423784735e-5
 u_2_376 dda_2_376 6.041613073085129e1
 u_2_377 COST 1e0
 u_2_377 dth_2_377 -4.1756906423784735e-5
 u_2_377 dda_2_377 6.041613073085129e1
 u_2_378 COST 1e0
 u_2_378 dth_2_378 -4.1756906423784735e-5
 u_2_378 dda_2_378 6.041613073085129e1
 u_2_379 COST 1e0
 u_2_379 dth_2_379 -4.1756906423784735e-5
 u_2_379 dda_2_379 6.041613073085129e1
 u_2_380 COST 1e0
 u_2_380 dth_2_380 -4.1756906423784735e-5
 u_2_380 dda_2_380 6.041613073085129e1
 u_2_381 COST 1e0
 u_2_381 dth_2_381 -4.1756906423784735e-5
 u_2_381 dda_2_381 6.041613073085129e1
 u_2_382 COST 1e0
 u_2_382 dth_2_382 -4.1756906423784735e-5
 u_2_382 dda_2_382 6.041613073085129e1
 u_2_383 COST 1e0
 u_2_383 dth_2_383 -4.1756906423784735e-5
 u_2_383 dda_2_383 6.041613073085129e1
 u_2_384 COST 1e0
 u_2_384 dth_2_384 -4.1756906423784735e-5
 u_2_384 dda_2_384 6.041613073085129e1
 u_2_385 COST 1e0
 u_2_385 dth_2_385 -4.1756906423784735e-5
 u_2_385 dda_2_385 6.041613073085129e1
 u_2_386 COST 1e0
 u_2_386 dth_2_386 -4.1756906423784735e-5
 u_2_386 dda_2_386 6.041613073085129e1
 u_2_387 COST 1e0
 u_2_387 dth_2_387 -4.1756906423784735e-5
 u_2_387 dda_2_387 6.041613073085129e1
 u_2_388 COST 1e0
 u_2_388 dth_2_388 -4.1756906423784735e-5
 u_2_388 dda_2_388 6.041613073085129e1
 u_2_389 COST 1e0
 u_2_389 dth_2_389 -4.1756906423784735e-5
 u_2_389 dda_2_389 6.041613073085129e1
 u_2_390 COST 1e0
 u_2_390 dth_2_390 -4.1756906423784735e-5
 u_2_390 dda_2_390 6.041613073085129e1
 u_2_391 COST 1e0
 u_2_391 dth_2_391 -4.1756906423784735e-5
 u_2_391 dda_2_391 6.041613073085129e1
 u_2_392 COST 1e0
 u_2_392 dth_2_392 -4.1756906423784735e-5
 u_2_392 dda_2_392 6.041613073085129e1
 u_2_393 COST 1e0
 u_2_393 dth_2_393 -4.1756906423784735e-5
 u_2_393 dda_2_393 6.041613073085129e1
 u_2_394 COST 1e0
 u_2_394 dth_2_394 -4.1756906423784735e-5
 u_2_394 dda_2_394 6.041613073085129e1
 u_2_395 COST 1e0
 u_2_395 dth_2_395 -4.1756906423784735e-5
 u_2_395 dda_2_395 6.041613073085129e1
 u_2_396 COST 1e0
 u_2_396 dth_2_396 -4.1756906423784735e-5
 u_2_396 dda_2_396 6.041613073085129e1
 u_2_397 COST 1e0
 u_2_397 dth_2_397 -4.1756906423784735e-5
 u_2_397 dda_2_397 6.041613073085129e1
 u_2_398 COST 1e0
 u_2_398 dth_2_398 -4.1756906423784735e-5
 u_2_398 dda_2_398 6.041613073085129e1
 u_2_399 COST 1e0
 u_2_399 dth_2_399 -4.1756906423784735e-5
 u_2_399 dda_2_399 6.041613073085129e1
 u_2_400 COST 1e0
 u_2_400 dth_2_400 -4.1756906423784735e-5
 u_2_400 dda_2_400 6.041613073085129e1
 u_2_401 COST 1e0
 u_2_401 dth_2_401 -4.1756906423784735e-5
 u_2_401 dda_2_401 6.041613073085129e1
 u_2_402 COST 1e0
 u_2_402 dth_2_402 -4.1756906423784735e-5
 u_2_402 dda_2_402 6.041613073085129e1
 u_2_403 COST 1e0
 u_2_403 dth_2_403 -4.1756906423784735e-5
 u_2_403 dda_2_403 6.041613073085129e1
 u_2_404 COST 1e0
 u_2_404 dth_2_404 -4.1756906423784735e-5
 u_2_404 dda_2_404 6.041613073085129e1
 u_2_405 COST 1e0
 u_2_405 dth_2_405 -4.1756906423784735e-5
 u_2_405 dda_2_405 6.041613073085129e1
 u_2_406 COST 1e0
 u_2_406 dth_2_406 -4.1756906423784735e-5
 u_2_406 dda_2_406 6.041613073085129e1
 u_2_407 COST 1e0
 u_2_407 dth_2_407 -4.1756906423784735e-5
 u_2_407 dda_2_407 6.041613073085129e1
 u_2_408 COST 1e0
 u_2_408 dth_2_408 -4.1756906423784735e-5
 u_2_408 dda_2_408 6.041613073085129e1
 u_2_409 COST 1e0
 u_2_409 dth_2_409 -4.1756906423784735e-5
 u_2_409 dda_2_409 6.041613073085129e1
 u_2_410 COST 1e0
 u_2_410 dth_2_410 -4.1756906423784735e-5
 u_2_410 dda_2_410 6.041613073085129e1
 u_2_411 COST 1e0
 u_2_411 dth_2_411 -4.1756906423784735e-5
 u_2_411 dda_2_411 6.041613073085129e1
 u_2_412 COST 1e0
 u_2_412 dth_2_412 -4.1756906423784735e-5
 u_2_412 dda_2_412 6.041613073085129e1
 u_2_413 COST 1e0
 u_2_413 dth_2_413 -4.1756906423784735e-5
 u_2_413 dda_2_413 6.041613073085129e1
 u_2_414 COST 1e0
 u_2_414 dth_2_414 -4.1756906423784735e-5
 u_2_414 dda_2_414 6.041613073085129e1
 u_2_415 COST 1e0
 u_2_415 dth_2_415 -4.1756906423784735e-5
 u_2_415 dda_2_415 6.041613073085129e1
 u_2_416 COST 1e0
 u_2_416 dth_2_416 -4.1756906423784735e-5
 u_2_416 dda_2_416 6.041613073085129e1
 u_2_417 COST 1e0
 u_2_417 dth_2_417 -4.1756906423784735e-5
 u_2_417 dda_2_417 6.041613073085129e1
 u_2_418 COST 1e0
 u_2_418 dth_2_418 -4.1756906423784735e-5
 u_2_418 dda_2_418 6.041613073085129e1
 u_2_419 COST 1e0
 u_2_419 dth_2_419 -4.1756906423784735e-5
 u_2_419 dda_2_419 6.041613073085129e1
 u_2_420 COST 1e0
 u_2_420 dth_2_420 -4.1756906423784735e-5
 u_2_420 dda_2_420 6.041613073085129e1
 u_2_421 COST 1e0
 u_2_421 dth_2_421 -4.1756906423784735e-5
 u_2_421 dda_2_421 6.041613073085129e1
 u_2_422 COST 1e0
 u_2_422 dth_2_422 -4.1756906423784735e-5
 u_2_422 dda_2_422 6.041613073085129e1
 u_2_423 COST 1e0
 u_2_423 dth_2_423 -4.1756906423784735e-5
 u_2_423 dda_2_423 6.041613073085129e1
 u_2_424 COST 1e0
 u_2_424 dth_2_424 -4.1756906423784735e-5
 u_2_424 dda_2_424 6.041613073085129e1
 u_2_425 COST 1e0
 u_2_425 dth_2_425 -4.1756906423784735e-5
 u_2_425 dda_2_425 6.041613073085129e1
 u_2_426 COST 1e0
 u_2_426 dth_2_426 -4.1756906423784735e-5
 u_2_426 dda_2_426 6.041613073085129e1
 u_2_427 COST 1e0
 u_2_427 dth_2_427 -4.1756906423784735e-5
 u_2_427 dda_2_427 6.041613073085129e1
 u_2_428 COST 1e0
 u_2_428 dth_2_428 -4.1756906423784735e-5
 u_2_428 dda_2_428 6.041613073085129e1
 u_2_429 COST 1e0
 u_2_429 dth_2_429 -4.1756906423784735e-5
 u_2_429 dda_2_429 6.041613073085129e1
 u_2_430 COST 1e0
 u_2_430 dth_2_430 -4.1756906423784735e-5
 u_2_430 dda_2_430 6.041613073085129e1
 u_2_431 COST 1e0
 u_2_431 dth_2_431 -4.1756906423784735e-5
 u_2_431 dda_2_431 6.041613073085129e1
 u_2_432 COST 1e0
 u_2_432 dth_2_432 -4.1756906423784735e-5
 u_2_432 dda_2_432 6.041613073085129e1
 u_2_433 COST 1e0
 u_2_433 dth_2_433 -4.1756906423784735e-5
 u_2_433 dda_2_433 6.041613073085129e1
 u_2_434 COST 1e0
 u_2_434 dth_2_434 -4.1756906423784735e-5
 u_2_434 dda_2_434 6.041613073085129e1
 u_2_435 COST 1e0
 u_2_435 dth_2_435 -4.1756906423784735e-5
 u_2_435 dda_2_435 6.041613073085129e1
 u_2_436 COST 1e0
 u_2_436 dth_2_436 -4.1756906423784735e-5
 u_2_436 dda_2_436 6.041613073085129e1
 u_2_437 COST 1e0
 u_2_437 dth_2_437 -4.1756906423784735e-5
 u_2_437 dda_2_437 6.041613073085129e1
 u_2_438 COST 1e0
 u_2_438 dth_2_438 -4.1756906423784735e-5
 u_2_438 dda_2_438 6.041613073085129e1
 u_2_439 COST 1e0
 u_2_439 dth_2_439 -4.1756906423784735e-5
 u_2_439 dda_2_439 6.041613073085129e1
 u_2_440 COST 1e0
 u_2_440 dth_2_440 -4.1756906423784735e-5
 u_2_440 dda_2_440 6.041613073085129e1
 u_2_441 COST 1e0
 u_2_441 dth_2_441 -4.1756906423784735e-5
 u_2_441 dda_2_441 6.041613073085129e1
 u_2_442 COST 1e0
 u_2_442 dth_2_442 -4.1756906423784735e-5
 u_2_442 dda_2_442 6.041613073085129e1
 u_2_443 COST 1e0
 u_2_443 dth_2_443 -4.1756906423784735e-5
 u_2_443 dda_2_443 6.041613073085129e1
 u_2_444 COST 1e0
 u_2_444 dth_2_444 -4.1756906423784735e-5
 u_2_444 dda_2_444 6.041613073085129e1
 u_2_445 COST 1e0
 u_2_445 dth_2_445 -4.1756906423784735e-5
 u_2_445 dda_2_445 6.041613073085129e1
 u_2_446 COST 1e0
 u_2_446 dth_2_446 -4.1756906423784735e-5
 u_2_446 dda_2_446 6.041613073085129e1
 u_2_447 COST 1e0
 u_2_447 dth_2_447 -4.1756906423784735e-5
 u_2_447 dda_2_447 6.041613073085129e1
 u_2_448 COST 1e0
 u_2_448 dth_2_448 -4.1756906423784735e-5
 u_2_448 dda_2_448 6.041613073085129e1
 u_2_449 COST 1e0
 u_2_449 dth_2_449 -4.1756906423784735e-5
 u_2_449 dda_2_449 6.041613073085129e1
 u_2_450 COST 1e0
 u_2_450 dth_2_450 -4.1756906423784735e-5
 u_2_450 dda_2_450 6.041613073085129e1
 u_2_451 COST 1e0
 u_2_451 dth_2_451 -4.1756906423784735e-5
 u_2_451 dda_2_451 6.041613073085129e1
 u_2_452 COST 1e0
 u_2_452 dth_2_452 -4.1756906423784735e-5
 u_2_452 dda_2_452 6.041613073085129e1
 u_2_453 COST 1e0
 u_2_453 dth_2_453 -4.1756906423784735e-5
 u_2_453 dda_2_453 6.041613073085129e1
 u_2_454 COST 1e0
 u_2_454 dth_2_454 -4.1756906423784735e-5
 u_2_454 dda_2_454 6.041613073085129e1
 u_2_455 COST 1e0
 u_2_455 dth_2_455 -4.1756906423784735e-5
 u_2_455 dda_2_455 6.041613073085129e1
 u_2_456 COST 1e0
 u_2_456 dth_2_456 -4.1756906423784735e-5
 u_2_456 dda_2_456 6.041613073085129e1
 u_2_457 COST 1e0
 u_2_457 dth_2_457 -4.1756906423784735e-5
 u_2_457 dda_2_457 6.041613073085129e1
 u_2_458 COST 1e0
 u_2_458 dth_2_458 -4.1756906423784735e-5
 u_2_458 dda_2_458 6.041613073085129e1
 u_2_459 COST 1e0
 u_2_459 dth_2_459 -4.1756906423784735e-5
 u_2_459 dda_2_459 6.041613073085129e1
 th_2_2 dth_2_1 1e0
 th_2_2 dth_2_2 -1e0
 th_2_2 absp_2_2 1e0
 th_2_2 absm_2_2 -1e0
 da_2_2 dda_2_1 1e0
 da_2_2 dth_2_2 1.382309853962949e-6
 da_2_2 dda_2_2 -1e0
 t_2_2 COST 1e0
 t_2_2 absp_2_2 -1e0
 t_2_2 absm_2_2 -1e0
 th_2_3 dth_2_2 1e0
 th_2_3 dth_2_3 -1e0
 th_2_3 absp_2_3 1e0
 th_2_3 absm_2_3 -1e0
 da_2_3 dda_2_2 1e0
 da_2_3 dth_2_3 1.382309853962949e-6
 da_2_3 dda_2_3 -1e0
 t_2_3 COST 1e0
 t_2_3 absp_2_3 -1e0
 t_2_3 absm_2_3 -1e0
 th_2_4 dth_2_3 1e0
 th_2_4 dth_2_4 -1e0
 th_2_4 absp_2_4 1e0
 th_2_4 absm_2_4 -1e0
 da_2_4 dda_2_3 1e0
 da_2_4 dth_2_4 1.382309853962949e-6
 da_2_4 dda_2_4 -1e0
 t_2_4 COST 1e0
 t_2_4 absp_2_4 -1e0
 t_2_4 absm_2_4 -1e0
 th_2_5 dth_2_4 1e0
 th_2_5 dth_2_5 -1e0
 th_2_5 absp_2_5 1e0
 th_2_5 absm_2_5 -1e0
 da_2_5 dda_2_4 1e0
 da_2_5 dth_2_5 1.382309853962949e-6
 da_2_5 dda_2_5 -1e0
 t_2_5 COST 1e0
 t_2_5 absp_2_5 -1e0
 t_2_5 absm_2_5 -1e0
 th_2_6 dth_2_5 1e0
 th_2_6 dth_2_6 -1e0
 th_2_6 absp_2_6 1e0
 th_2_6 absm_2_6 -1e0
 da_2_6 dda_2_5 1e0
 da_2_6 dth_2_6 1.382309853962949e-6
 da_2_6 dda_2_6 -1e0
 t_2_6 COST 1e0
 t_2_6 absp_2_6 -1e0
 t_2_6 absm_2_6 -1e0
 th_2_7 dth_2_6 1e0
 th_2_7 dth_2_7 -1e0
 th_2_7 absp_2_7 1e0
 th_2_7 absm_2_7 -1e0
 da_2_7 dda_2_6 1e0
 da_2_7 dth_2_7 1.382309853962949e-6
 da_2_7 dda_2_7 -1e0
 t_2_7 COST 1e0
 t_2_7 absp_2_7 -1e0
 t_2_7 absm_2_7 -1e0
 th_2_8 dth_2_7 1e0
 th_2_8 dth_2_8 -1e0
 th_2_8 absp_2_8 1e0
 th_2_8 absm_2_8 -1e0
 da_2_8 dda_2_7 1e0
 da_2_8 dth_2_8 1.382309853962949e-6
 da_2_8 dda_2_8 -1e0
 t_2_8 COST 1e0
 t_2_8 absp_2_8 -1e0
 t_2_8 absm_2_8 -1e0
 th_2_9 dth_2_8 1e0
 th_2_9 dth_2_9 -1e0
 th_2_9 absp_2_9 1e0
 th_2_9 absm_2_9 -1e0
 da_2_9 dda_2_8 1e0
 da_2_9 dth_2_9 1.382309853962949e-6
 da_2_9 dda_2_9 -1e0
 t_2_9 COST 1e0
 t_2_9 absp_2_9 -1e0
 t_2_9 absm_2_9 -1e0
 th_2_10 dth_2_9 1e0
 th_2_10 dth_2_10 -1e0
 th_2_10 absp_2_10 1e0
 th_2_10 absm_2_10 -1e0
 da_2_10 dda_2_9 1e0
 da_2_10 dth_2_10 1.382309853962949e-6
 da_2_10 dda_2_10 -1e0
 t_2_10 COST 1e0
 t_2_10 absp_2_10 -1e0
 t_2_10 absm_2_10 -1e0
 th_2_11 dth_2_10 1e0
 th_2_11 dth_2_11 -1e0
 th_2_11 absp_2_11 1e0
 th_2_11 absm_2_11 -1e0
 da_2_11 dda_2_10 1e0
 da_2_11 dth_2_11 1.382309853962949e-6
 da_2_11 dda_2_11 -1e0
 t_2_11 COST 1e0
 t_2_11 absp_2_11 -1e0
 t_2_11 absm_2_11 -1e0
 th_2_12 dth_2_11 1e0
 th_2_12 dth_2_12 -1e0
 th_2_12 absp_2_12 1e0
 th_2_12 absm_2_12 -1e0
 da_2_12 dda_2_11 1e0
 da_2_12 dth_2_12 1.382309853962949e-6
 da_2_12 dda_2_12 -1e0
 t_2_12 COST 1e0
 t_2_12 absp_2_12 -1e0
 t_2_12 absm_2_12 -1e0
 th_2_13 dth_2_12 1e0
 th_2_13 dth_2_13 -1e0
 th_2_13 absp_2_13 1e0
 th_2_13 absm_2_13 -1e0
 da_2_13 dda_2_12 1e0
 da_2_13 dth_2_13 1.382309853962949e-6
 da_2_13 dda_2_13 -1e0
 t_2_13 COST 1e0
 t_2_13 absp_2_13 -1e0
 t_2_13 absm_2_13 -1e0
 th_2_14 dth_2_13 1e0
 th_2_14 dth_2_14 -1e0
 th_2_14 absp_2_14 1e0
 th_2_14 absm_2_14 -1e0
 da_2_14 dda_2_13 1e0
 da_2_14 dth_2_14 1.382309853962949e-6
 da_2_14 dda_2_14 -1e0
 t_2_14 COST 1e0
 t_2_14 absp_2_14 -1e0
 t_2_14 absm_2_14 -1e0
 th_2_15 dth_2_14 1e0
 th_2_15 dth_2_15 -1e0
 th_2_15 absp_2_15 1e0
 th_2_15 absm_2_15 -1e0
 da_2_15 dda_2_14 1e0
 da_2_15 dth_2_15 1.382309853962949e-6
 da_2_15 dda_2_15 -1e0
 t_2_15 COST 1e0
 t_2_15 absp_2_15 -1e0
 t_2_15 absm_2_15 -1e0
 th_2_16 dth_2_15 1e0
 th_2_16 dth_2_16 -1e0
 th_2_16 absp_2_16 1e0
 th_2_16 absm_2_16 -1e0
 da_2_16 dda_2_15 1e0
 da_2_16 dth_2_16 1.382309853962949e-6
 da_2_16 dda_2_16 -1e0
 t_2_16 COST 1e0
 t_2_16 absp_2_16 -1e0
 t_2_16 absm_2_16 -1e0
 th_2_17 dth_2_16 1e0
 th_2_17 dth_2_17 -1e0
 th_2_17 absp_2_17 1e0
 th_2_17 absm_2_17 -1e0
 da_2_17 dda_2_16 1e0
 da_2_17 dth_2_17 1.382309853962949e-6
 da_2_17 dda_2_17 -1e0
 t_2_17 COST 1e0
 t_2_17 absp_2_17 -1e0
 t_2_17 absm_2_17 -1e0
 th_2_18 dth_2_17 1e0
 th_2_18 dth_2_18 -1e0
 th_2_18 absp_2_18 1e0
 th_2_18 absm_2_18 -1e0
 da_2_18 dda_2_17 1e0
 da_2_18 dth_2_18 1.382309853962949e-6
 da_2_18 dda_2_18 -1e0
 t_2_18 COST 1e0
 t_2_18 absp_2_18 -1e0
 t_2_18 absm_2_18 -1e0
 th_2_19 dth_2_18 1e0
 th_2_19 dth_2_19 -1e0
 th_2_19 absp_2_19 1e0
 th_2_19 absm_2_19 -1e0
 da_2_19 dda_2_18 1e0
 da_2_19 dth_2_19 1.382309853962949e-6
 da_2_19 dda_2_19 -1e0
 t_2_19 COST 1e0
 t_2_19 absp_2_19 -1e0
 t_2_19 absm_2_19 -1e0
 th_2_20 dth_2_19 1e0
 th_2_20 dth_2_20 -1e0
 th_2_20 absp_2_20 1e0
 th_2_20 absm_2_20 -1e0
 da_2_20 dda_2_19 1e0
 da_2_20 dth_2_20 1.382309853962949e-6
 da_2_20 dda_2_20 -1e0
 t_2_20 COST 1e0
 t_2_20 absp_2_20 -1e0
 t_2_20 absm_2_20 -1e0
 th_2_21 dth_2_20 1e0
 th_2_21 dth_2_21 -1e0
 th_2_21 absp_2_21 1e0
 th_2_21 absm_2_21 -1e0
 da_2_21 dda_2_20 1e0
 da_2_21 dth_2_21 1.382309853962949e-6
 da_2_21 dda_2_21 -1e0
 t_2_21 COST 1e0
 t_2_21 absp_2_21 -1e0
 t_2_21 absm_2_21 -1e0
 th_2_22 dth_2_21 1e0
 th_2_22 dth_2_22 -1e0
 th_2_22 absp_2_22 1e0
 th_2_22 absm_2_22 -1e0
 da_2_22 dda_2_21 1e0
 da_2_22 dth_2_22 1.382309853962949e-6
 da_2_22 dda_2_22 -1e0
 t_2_22 COST 1e0
 t_2_22 absp_2_22 -1e0
 t_2_22 absm_2_22 -1e0
 th_2_23 dth_2_22 1e0
 th_2_23 dth_2_23 -1e0
 th_2_23 absp_2_23 1e0
 th_2_23 absm_2_23 -1e0
 da_2_23 dda_2_22 1e0
 da_2_23 dth_2_23 1.382309853962949e-6
 da_2_23 dda_2_23 -1e0
 t_2_23 COST 1e0
 t_2_23 absp_2_23 -1e0
 t_2_23 absm_2_23 -1e0
 th_2_24 dth_2_23 1e0
 th_2_24 dth_2_24 -1e0
 th_2_24 absp_2_24 1e0
 th_2_24 absm_2_24 -1e0
 da_2_24 dda_2_23 1e0
 da_2_24 dth_2_24 1.382309853962949e-6
 da_2_24 dda_2_24 -1e0
 t_2_24 COST 1e0
 t_2_24 absp_2_24 -1e0
 t_2_24 absm_2_24 -1e0
 th_2_25 dth_2_24 1e0
 th_2_25 dth_2_25 -1e0
 th_2_25 absp_2_25 1e0
 th_2_25 absm_2_25 -1e0
 da_2_25 dda_2_24 1e0
 da_2_25 dth_2_25 1.382309853962949e-6
 da_2_25 dda_2_25 -1e0
 t_2_25 COST 1e0
 t_2_25 absp_2_25 -1e0
 t_2_25 absm_2_25 -1e0
 th_2_26 dth_2_25 1e0
 th_2_26 dth_2_26 -1e0
 th_2_26 absp_2_26 1e0
 th_2_26 absm_2_26 -1e0
 da_2_26 dda_2_25 1e0
 da_2_26 dth_2_26 1.382309853962949e-6
 da_2_26 dda_2_26 -1e0
 t_2_26 COST 1e0
 t_2_26 absp_2_26 -1e0
 t_2_26 absm_2_26 -1e0
 th_2_27 dth_2_26 1e0
 th_2_27 dth_2_27 -1e0
 th_2_27 absp_2_27 1e0
 th_2_27 absm_2_27 -1e0
 da_2_27 dda_2_26 1e0
 da_2_27 dth_2_27 1.382309853962949e-6
 da_2_27 dda_2_27 -1e0
 t_2_27 COST 1e0
 t_2_27 absp_2_27 -1e0
 t_2_27 absm_2_27 -1e0
 th_2_28 dth_2_27 1e0
 th_2_28 dth_2_28 -1e0
 th_2_28 absp_2_28 1e0
 th_2_28 absm_2_28 -1e0
 da_2_28 dda_2_27 1e0
 da_2_28 dth_2_28 1.382309853962949e-6
 da_2_28 dda_2_28 -1e0
 t_2_28 COST 1e0
 t_2_28 absp_2_28 -1e0
 t_2_28 absm_2_28 -1e0
 th_2_29 dth_2_28 1e0
 th_2_29 dth_2_29 -1e0
 th_2_29 absp_2_29 1e0
 th_2_29 absm_2_29 -1e0
 da_2_29 dda_2_28 1e0
 da_2_29 dth_2_29 1.382309853962949e-6
 da_2_29 dda_2_29 -1e0
 t_2_29 COST 1e0
 t_2_29 absp_2_29 -1e0
 t_2_29 absm_2_29 -1e0
 th_2_30 dth_2_29 1e0
 th_2_30 dth_2_30 -1e0
 th_2_30 absp_2_30 1e0
 th_2_30 absm_2_30 -1e0
 da_2_30 dda_2_29 1e0
 da_2_30 dth_2_30 1.382309853962949e-6
 da_2_30 dda_2_30 -1e0
 t_2_30 COST 1e0
 t_2_30 absp_2_30 -1e0
 t_2_30 absm_2_30 -1e0
 th_2_31 dth_2_30 1e0
 th_2_31 dth_2_31 -1e0
 th_2_31 absp_2_31 1e0
 th_2_31 absm_2_31 -1e0
 da_2_31 dda_2_30 1e0
 da_2_31 dth_2_31 1.382309853962949e-6
 da_2_31 dda_2_31 -1e0
 t_2_31 COST 1e0
 t_2_31 absp_2_31 -1e0
 t_2_31 absm_2_31 -1e0
 th_2_32 dth_2_31 1e0
 th_2_32 dth_2_32 -1e0
 th_2_32 absp_2_32 1e0
 th_2_32 absm_2_32 -1e0
 da_2_32 dda_2_31 1e0
 da_2_32 dth_2_32 1.382309853962949e-6
 da_2_32 dda_2_32 -1e0
 t_2_32 COST 1e0
 t_2_32 absp_2_32 -1e0
 t_2_32 absm_2_32 -1e0
 th_2_33 dth_2_32 1e0
 th_2_33 dth_2_33 -1e0
 th_2_33 absp_2_33 1e0
 th_2_33 absm_2_33 -1e0
 da_2_33 dda_2_32 1e0
 da_2_33 dth_2_33 1.382309853962949e-6
 da_2_33 dda_2_33 -1e0
 t_2_33 COST 1e0
 t_2_33 absp_2_33 -1e0
 t_2_33 absm_2_33 -1e0
 th_2_34 dth_2_33 1e0
 th_2_34 dth_2_34 -1e0
 th_2_34 absp_2_34 1e0
 th_2_34 absm_2_34 -1e0
 da_2_34 dda_2_33 1e0
 da_2_34 dth_2_34 1.382309853962949e-6
 da_2_34 dda_2_34 -1e0
 t_2_34 COST 1e0
 t_2_34 absp_2_34 -1e0
 t_2_34 absm_2_34 -1e0
 th_2_35 dth_2_34 1e0
 th_2_35 dth_2_35 -1e0
 th_2_35 absp_2_35 1e0
 th_2_35 absm_2_35 -1e0
 da_2_35 dda_2_34 1e0
 da_2_35 dth_2_35 1.382309853962949e-6
 da_2_35 dda_2_35 -1e0
 t_2_35 COST 1e0
 t_2_35 absp_2_35 -1e0
 t_2_35 absm_2_35 -1e0
 th_2_36 dth_2_35 1e0
 th_2_36 dth_2_36 -1e0
 th_2_36 absp_2_36 1e0
 th_2_36 absm_2_36 -1e0
 da_2_36 dda_2_35 1e0
 da_2_36 dth_2_36 1.382309853962949e-6
 da_2_36 dda_2_36 -1e0
 t_2_36 COST 1e0
 t_2_36 absp_2_36 -1e0
 t_2_36 absm_2_36 -1e0
 th_2_37 dth_2_36 1e0
 th_2_37 dth_2_37 -1e0
 th_2_37 absp_2_37 1e0
 th_2_37 absm_2_37 -1e0
 da_2_37 dda_2_36 1e0
 da_2_37 dth_2_37 1.382309853962949e-6
 da_2_37 dda_2_37 -1e0
 t_2_37 COST 1e0
 t_2_37 absp_2_37 -1e0
 t_2_37 absm_2_37 -1e0
 th_2_38 dth_2_37 1e0
 th_2_38 dth_2_38 -1e0
 th_2_38 absp_2_38 1e0
 th_2_38 absm_2_38 -1e0
 da_2_38 dda_2_37 1e0
 da_2_38 dth_2_38 1.382309853962949e-6
 da_2_38 dda_2_38 -1e0
 t_2_38 COST 1e0
 t_2_38 absp_2_38 -1e0
 t_2_38 absm_2_38 -1e0
 th_2_39 dth_2_38 1e0
 th_2_39 dth_2_39 -1e0
 th_2_39 absp_2_39 1e0
 th_2_39 absm_2_39 -1e0
 da_2_39 dda_2_38 1e0
 da_2_39 dth_2_39 1.382309853962949e-6
 da_2_39 dda_2_39 -1e0
 t_2_39 COST 1e0
 t_2_39 absp_2_39 -1e0
 t_2_39 absm_2_39 -1e0
 th_2_40 dth_2_39 1e0
 th_2_40 dth_2_40 -1e0
 th_2_40 absp_2_40 1e0
 th_2_40 absm_2_40 -1e0
 da_2_40 dda_2_39 1e0
 da_2_40 dth_2_40 1.382309853962949e-6
 da_2_40 dda_2_40 -1e0
 t_2_40 COST 1e0
 t_2_40 absp_2_40 -1e0
 t_2_40 absm_2_40 -1e0
 th_2_41 dth_2_40 1e0
 th_2_41 dth_2_41 -1e0
 th_2_41 absp_2_41 1e0
 th_2_41 absm_2_41 -1e0
 da_2_41 dda_2_40 1e0
 da_2_41 dth_2_41 1.382309853962949e-6
 da_2_41 dda_2_41 -1e0
 t_2_41 COST 1e0
 t_2_41 absp_2_41 -1e0
 t_2_41 absm_2_41 -1e0
 th_2_42 dth_2_41 1e0
 th_2_42 dth_2_42 -1e0
 th_2_42 absp_2_42 1e0
 th_2_42 absm_2_42 -1e0
 da_2_42 dda_2_41 1e0
 da_2_42 dth_2_42 1.382309853962949e-6
 da_2_42 dda_2_42 -1e0
 t_2_42 COST 1e0
 t_2_42 absp_2_42 -1e0
 t_2_42 absm_2_42 -1e0
 th_2_43 dth_2_42 1e0
 th_2_43 dth_2_43 -1e0
 th_2_43 absp_2_43 1e0
 th_2_43 absm_2_43 -1e0
 da_2_43 dda_2_42 1e0
 da_2_43 dth_2_43 1.382309853962949e-6
 da_2_43 dda_2_43 -1e0
 t_2_43 COST 1e0
 t_2_43 absp_2_43 -1e0
 t_2_43 absm_2_43 -1e0
 th_2_44 dth_2_43 1e0
 th_2_44 dth_2_44 -1e0
 th_2_44 absp_2_44 1e0
 th_2_44 absm_2_44 -1e0
 da_2_44 dda_2_43 1e0
 da_2_44 dth_2_44 1.382309853962949e-6
 da_2_44 dda_2_44 -1e0
 t_2_44 COST 1e0
 t_2_44 absp_2_44 -1e0
 t_2_44 absm_2_44 -1e0
 th_2_45 dth_2_44 1e0
 th_2_45 dth_2_45 -1e0
 th_2_45 absp_2_45 1e0
 th_2_45 absm_2_45 -1e0
 da_2_45 dda_2_44 1e0
 da_2_45 dth_2_45 1.382309853962949e-6
 da_2_45 dda_2_45 -1e0
 t_2_45 COST 1e0
 t_2_45 absp_2_45 -1e0
 t_2_45 absm_2_45 -1e0
 th_2_46 dth_2_45 1e0
 th_2_46 dth_2_46 -1e0
 th_2_46 absp_2_46 1e0
 th_2_46 absm_2_46 -1e0
 da_2_46 dda_2_45 1e0
 da_2_46 dth_2_46 1.382309853962949e-6
 da_2_46 dda_2_46 -1e0
 t_2_46 COST 1e0
 t_2_46 absp_2_46 -1e0
 t_2_46 absm_2_46 -1e0
 th_2_47 dth_2_46 1e0
 th_2_47 dth_2_47 -1e0
 th_2_47 absp_2_47 1e0
 th_2_47 absm_2_47 -1e0
 da_2_47 dda_2_46 1e0
 da_2_47 dth_2_47 1.382309853962949e-6
 da_2_47 dda_2_47 -1e0
 t_2_47 COST 1e0
 t_2_47 absp_2_47 -1e0
 t_2_47 absm_2_47 -1e0
 th_2_48 dth_2_47 1e0
 th_2_48 dth_2_48 -1e0
 th_2_48 absp_2_48 1e0
 th_2_48 absm_2_48 -1e0
 da_2_48 dda_2_47 1e0
 da_2_48 dth_2_48 1.382309853962949e-6
 da_2_48 dda_2_48 -1e0
 t_2_48 COST 1e0
 t_2_48 absp_2_48 -1e0
 t_2_48 absm_2_48 -1e0
 th_2_49 dth_2_48 1e0
 th_2_49 dth_2_49 -1e0
 th_2_49 absp_2_49 1e0
 th_2_49 absm_2_49 -1e0
 da_2_49 dda_2_48 1e0
 da_2_49 dth_2_49 1.382309853962949e-6
 da_2_49 dda_2_49 -1e0
 t_2_49 COST 1e0
 t_2_49 absp_2_49 -1e0
 t_2_49 absm_2_49 -1e0
 th_2_50 dth_2_49 1e0
 th_2_50 dth_2_50 -1e0
 th_2_50 absp_2_50 1e0
 th_2_50 absm_2_50 -1e0
 da_2_50 dda_2_49 1e0
 da_2_50 dth_2_50 1.382309853962949e-6
 da_2_50 dda_2_50 -1e0
 t_2_50 COST 1e0
 t_2_50 absp_2_50 -1e0
 t_2_50 absm_2_50 -1e0
 th_2_51 dth_2_50 1e0
 th_2_51 dth_2_51 -1e0
 th_2_51 absp_2_51 1e0
 th_2_51 absm_2_51 -1e0
 da_2_51 dda_2_50 1e0
 da_2_51 dth_2_51 1.382309853962949e-6
 da_2_51 dda_2_51 -1e0
 t_2_51 COST 1e0
 t_2_51 absp_2_51 -1e0
 t_2_51 absm_2_51 -1e0
 th_2_52 dth_2_51 1e0
 th_2_52 dth_2_52 -1e0
 th_2_52 absp_2_52 1e0
 th_2_52 absm_2_52 -1e0
 da_2_52 dda_2_51 1e0
 da_2_52 dth_2_52 1.382309853962949e-6
 da_2_52 dda_2_52 -1e0
 t_2_52 COST 1e0
 t_2_52 absp_2_52 -1e0
 t_2_52 absm_2_52 -1e0
 th_2_53 dth_2_52 1e0
 th_2_53 dth_2_53 -1e0
 th_2_53 absp_2_53 1e0
 th_2_53 absm_2_53 -1e0
 da_2_53 dda_2_52 1e0
 da_2_53 dth_2_53 1.382309853962949e-6
 da_2_53 dda_2_53 -1e0
 t_2_53 COST 1e0
 t_2_53 absp_2_53 -1e0
 t_2_53 absm_2_53 -1e0
 th_2_54 dth_2_53 1e0
 th_2_54 dth_2_54 -1e0
 th_2_54 absp_2_54 1e0
 th_2_54 absm_2_54 -1e0
 da_2_54 dda_2_53 1e0
 da_2_54 dth_2_54 1.382309853962949e-6
 da_2_54 dda_2_54 -1e0
 t_2_54 COST 1e0
 t_2_54 absp_2_54 -1e0
 t_2_54 absm_2_54 -1e0
 th_2_55 dth_2_54 1e0
 th_2_55 dth_2_55 -1e0
 th_2_55 absp_2_55 1e0
 th_2_55 absm_2_55 -1e0
 da_2_55 dda_2_54 1e0
 da_2_55 dth_2_55 1.382309853962949e-6
 da_2_55 dda_2_55 -1e0
 t_2_55 COST 1e0
 t_2_55 absp_2_55 -1e0
 t_2_55 absm_2_55 -1e0
 th_2_56 dth_2_55 1e0
 th_2_56 dth_2_56 -1e0
 th_2_56 absp_2_56 1e0
 th_2_56 absm_2_56 -1e0
 da_2_56 dda_2_55 1e0
 da_2_56 dth_2_56 1.382309853962949e-6
 da_2_56 dda_2_56 -1e0
 t_2_56 COST 1e0
 t_2_56 absp_2_56 -1e0
 t_2_56 absm_2_56 -1e0
 th_2_57 dth_2_56 1e0
 th_2_57 dth_2_57 -1e0
 th_2_57 absp_2_57 1e0
 th_2_57 absm_2_57 -1e0
 da_2_57 dda_2_56 1e0
 da_2_57 dth_2_57 1.382309853962949e-6
 da_2_57 dda_2_57 -1e0
 t_2_57 COST 1e0
 t_2_57 absp_2_57 -1e0
 t_2_57 absm_2_57 -1e0
 th_2_58 dth_2_57 1e0
 th_2_58 dth_2_58 -1e0
 th_2_58 absp_2_58 1e0
 th_2_58 absm_2_58 -1e0
 da_2_58 dda_2_57 1e0
 da_2_58 dth_2_58 1.382309853962949e-6
 da_2_58 dda_2_58 -1e0
 t_2_58 COST 1e0
 t_2_58 absp_2_58 -1e0
 t_2_58 absm_2_58 -1e0
 th_2_59 dth_2_58 1e0
 th_2_59 dth_2_59 -1e0
 th_2_59 absp_2_59 1e0
 th_2_59 absm_2_59 -1e0
 da_2_59 dda_2_58 1e0
 da_2_59 dth_2_59 1.382309853962949e-6
 da_2_59 dda_2_59 -1e0
 t_2_59 COST 1e0
 t_2_59 absp_2_59 -1e0
 t_2_59 absm_2_59 -1e0
 th_2_60 dth_2_59 1e0
 th_2_60 dth_2_60 -1e0
 th_2_60 absp_2_60 1e0
 th_2_60 absm_2_60 -1e0
 da_2_60 dda_2_59 1e0
 da_2_60 dth_2_60 1.382309853962949e-6
 da_2_60 dda_2_60 -1e0
 t_2_60 COST 1e0
 t_2_60 absp_2_60 -1e0
 t_2_60 absm_2_60 -1e0
 th_2_61 dth_2_60 1e0
 th_2_61 dth_2_61 -1e0
 th_2_61 absp_2_61 1e0
 th_2_61 absm_2_61 -1e0
 da_2_61 dda_2_60 1e0
 da_2_61 dth_2_61 1.382309853962949e-6
 da_2_61 dda_2_61 -1e0
 t_2_61 COST 1e0
 t_2_61 absp_2_61 -1e0
 t_2_61 absm_2_61 -1e0
 th_2_62 dth_2_61 1e0
 th_2_62 dth_2_62 -1e0
 th_2_62 absp_2_62 1e0
 th_2_62 absm_2_62 -1e0
 da_2_62 dda_2_61 1e0
 da_2_62 dth_2_62 1.382309853962949e-6
 da_2_62 dda_2_62 -1e0
 t_2_62 COST 1e0
 t_2_62 absp_2_62 -1e0
 t_2_62 absm_2_62 -1e0
 th_2_63 dth_2_62 1e0
 th_2_63 dth_2_63 -1e0
 th_2_63 absp_2_63 1e0
 th_2_63 absm_2_63 -1e0
 da_2_63 dda_2_62 1e0
 da_2_63 dth_2_63 1.382309853962949e-6
 da_2_63 dda_2_63 -1e0
 t_2_63 COST 1e0
 t_2_63 absp_2_63 -1e0
 t_2_63 absm_2_63 -1e0
 th_2_64 dth_2_63 1e0
 th_2_64 dth_2_64 -1e0
 th_2_64 absp_2_64 1e0
 th_2_64 absm_2_64 -1e0
 da_2_64 dda_2_63 1e0
 da_2_64 dth_2_64 1.382309853962949e-6
 da_2_64 dda_2_64 -1e0
 t_2_64 COST 1e0
 t_2_64 absp_2_64 -1e0
 t_2_64 absm_2_64 -1e0
 th_2_65 dth_2_64 1e0
 th_2_65 dth_2_65 -1e0
 th_2_65 absp_2_65 1e0
 th_2_65 absm_2_65 -1e0
 da_2_65 dda_2_64 1e0
 da_2_65 dth_2_65 1.382309853962949e-6
 da_2_65 dda_2_65 -1e0
 t_2_65 COST 1e0
 t_2_65 absp_2_65 -1e0
 t_2_65 absm_2_65 -1e0
 th_2_66 dth_2_65 1e0
 th_2_66 dth_2_66 -1e0
 th_2_66 absp_2_66 1e0
 th_2_66 absm_2_66 -1e0
 da_2_66 dda_2_65 1e0
 da_2_66 dth_2_66 1.382309853962949e-6
 da_2_66 dda_2_66 -1e0
 t_2_66 COST 1e0
 t_2_66 absp_2_66 -1e0
 t_2_66 absm_2_66 -1e0
 th_2_67 dth_2_66 1e0
 th_2_67 dth_2_67 -1e0
 th_2_67 absp_2_67 1e0
 th_2_67 absm_2_67 -1e0
 da_2_67 dda_2_66 1e0
 da_2_67 dth_2_67 1.382309853962949e-6
 da_2_67 dda_2_67 -1e0
 t_2_67 COST 1e0
 t_2_67 absp_2_67 -1e0
 t_2_67 absm_2_67 -1e0
 th_2_68 dth_2_67 1e0
 th_2_68 dth_2_68 -1e0
 th_2_68 absp_2_68 1e0
 th_2_68 absm_2_68 -1e0
 da_2_68 dda_2_67 1e0
 da_2_68 dth_2_68 1.382309853962949e-6
 da_2_68 dda_2_68 -1e0
 t_2_68 COST 1e0
 t_2_68 absp_2_68 -1e0
 t_2_68 absm_2_68 -1e0
 th_2_69 dth_2_68 1e0
 th_2_69 dth_2_69 -1e0
 th_2_69 absp_2_69 1e0
 th_2_69 absm_2_69 -1e0
 da_2_69 dda_2_68 1e0
 da_2_69 dth_2_69 1.382309853962949e-6
 da_2_69 dda_2_69 -1e0
 t_2_69 COST 1e0
 t_2_69 absp_2_69 -1e0
 t_2_69 absm_2_69 -1e0
 th_2_70 dth_2_69 1e0
 th_2_70 dth_2_70 -1e0
 th_2_70 absp_2_70 1e0
 th_2_70 absm_2_70 -1e0
 da_2_70 dda_2_69 1e0
 da_2_70 dth_2_70 1.382309853962949e-6
 da_2_70 dda_2_70 -1e0
 t_2_70 COST 1e0
 t_2_70 absp_2_70 -1e0
 t_2_70 absm_2_70 -1e0
 th_2_71 dth_2_70 1e0
 th_2_71 dth_2_71 -1e0
 th_2_71 absp_2_71 1e0
 th_2_71 absm_2_71 -1e0
 da_2_71 dda_2_70 1e0
 da_2_71 dth_2_71 1.382309853962949e-6
 da_2_71 dda_2_71 -1e0
 t_2_71 COST 1e0
 t_2_71 absp_2_71 -1e0
 t_2_71 absm_2_71 -1e0
 th_2_72 dth_2_71 1e0
 th_2_72 dth_2_72 -1e0
 th_2_72 absp_2_72 1e0
 th_2_72 absm_2_72 -1e0
 da_2_72 dda_2_71 1e0
 da_2_72 dth_2_72 1.382309853962949e-6
 da_2_72 dda_2_72 -1e0
 t_2_72 COST 1e0
 t_2_72 absp_2_72 -1e0
 t_2_72 absm_2_72 -1e0
 th_2_73 dth_2_72 1e0
 th_2_73 dth_2_73 -1e0
 th_2_73 absp_2_73 1e0
 th_2_73 absm_2_73 -1e0
 da_2_73 dda_2_72 1e0
 da_2_73 dth_2_73 1.382309853962949e-6
 da_2_73 dda_2_73 -1e0
 t_2_73 COST 1e0
 t_2_73 absp_2_73 -1e0
 t_2_73 absm_2_73 -1e0
 th_2_74 dth_2_73 1e0
 th_2_74 dth_2_74 -1e0
 th_2_74 absp_2_74 1e0
 th_2_74 absm_2_74 -1e0
 da_2_74 dda_2_73 1e0
 da_2_74 dth_2_74 1.382309853962949e-6
 da_2_74 dda_2_74 -1e0
 t_2_74 COST 1e0
 t_2_74 absp_2_74 -1e0
 t_2_74 absm_2_74 -1e0
 th_2_75 dth_2_74 1e0
 th_2_75 dth_2_75 -1e0
 th_2_75 absp_2_75 1e0
 th_2_75 absm_2_75 -1e0
 da_2_75 dda_2_74 1e0
 da_2_75 dth_2_75 1.382309853962949e-6
 da_2_75 dda_2_75 -1e0
 t_2_75 COST 1e0
 t_2_75 absp_2_75 -1e0
 t_2_75 absm_2_75 -1e0
 th_2_76 dth_2_75 1e0
 th_2_76 dth_2_76 -1e0
 th_2_76 absp_2_76 1e0
 th_2_76 absm_2_76 -1e0
 da_2_76 dda_2_75 1e0
 da_2_76 dth_2_76 1.382309853962949e-6
 da_2_76 dda_2_76 -1e0
 t_2_76 COST 1e0
 t_2_76 absp_2_76 -1e0
 t_2_76 absm_2_76 -1e0
 th_2_77 dth_2_76 1e0
 th_2_77 dth_2_77 -1e0
 th_2_77 absp_2_77 1e0
 th_2_77 absm_2_77 -1e0
 da_2_77 dda_2_76 1e0
 da_2_77 dth_2_77 1.382309853962949e-6
 da_2_77 dda_2_77 -1e0
 t_2_77 COST 1e0
 t_2_77 absp_2_77 -1e0
 t_2_77 absm_2_77 -1e0
 th_2_78 dth_2_77 1e0
 th_2_78 dth_2_78 -1e0
 th_2_78 absp_2_78 1e0
 th_2_78 absm_2_78 -1e0
 da_2_78 dda_2_77 1e0
 da_2_78 dth_2_78 1.382309853962949e-6
 da_2_78 dda_2_78 -1e0
 t_2_78 COST 1e0
 t_2_78 absp_2_78 -1e0
 t_2_78 absm_2_78 -1e0
 th_2_79 dth_2_78 1e0
 th_2_79 dth_2_79 -1e0
 th_2_79 absp_2_79 1e0
 th_2_79 absm_2_79 -1e0
 da_2_79 dda_2_78 1e0
 da_2_79 dth_2_79 1.382309853962949e-6
 da_2_79 dda_2_79 -1e0
 t_2_79 COST 1e0
 t_2_79 absp_2_79 -1e0
 t_2_79 absm_2_79 -1e0
 th_2_80 dth_2_79 1e0
 th_2_80 dth_2_80 -1e0
 th_2_80 absp_2_80 1e0
 th_2_80 absm_2_80 -1e0
 da_2_80 dda_2_79 1e0
 da_2_80 dth_2_80 1.382309853962949e-6
 da_2_80 dda_2_80 -1e0
 t_2_80 COST 1e0
 t_2_80 absp_2_80 -1e0
 t_2_80 absm_2_80 -1e0
 th_2_81 dth_2_80 1e0
 th_2_81 dth_2_81 -1e0
 th_2_81 absp_2_81 1e0
 th_2_81 absm_2_81 -1e0
 da_2_81 dda_2_80 1e0
 da_2_81 dth_2_81 1.382309853962949e-6
 da_2_81 dda_2_81 -1e0
 t_2_81 COST 1e0
 t_2_81 absp_2_81 -1e0
 t_2_81 absm_2_81 -1e0
 th_2_82 dth_2_81 1e0
 th_2_82 dth_2_82 -1e0
 th_2_82 absp_2_82 1e0
 th_2_82 absm_2_82 -1e0
 da_2_82 dda_2_81 1e0
 da_2_82 dth_2_82 1.382309853962949e-6
 da_2_82 dda_2_82 -1e0
 t_2_82 COST 1e0
 t_2_82 absp_2_82 -1e0
 t_2_82 absm_2_82 -1e0
 th_2_83 dth_2_82 1e0
 th_2_83 dth_2_83 -1e0
 th_2_83 absp_2_83 1e0
 th_2_83 absm_2_83 -1e0
 da_2_83 dda_2_82 1e0
 da_2_83 dth_2_83 1.382309853962949e-6
 da_2_83 dda_2_83 -1e0
 t_2_83 COST 1e0
 t_2_83 absp_2_83 -1e0
 t_2_83 absm_2_83 -1e0
 th_2_84 dth_2_83 1e0
 th_2_84 dth_2_84 -1e0
 th_2_84 absp_2_84 1e0
 th_2_84 absm_2_84 -1e0
 da_2_84 dda_2_83 1e0
 da_2_84 dth_2_84 1.382309853962949e-6
 da_2_84 dda_2_84 -1e0
 t_2_84 COST 1e0
 t_2_84 absp_2_84 -1e0
 t_2_84 absm_2_84 -1e0
 th_2_85 dth_2_84 1e0
 th_2_85 dth_2_85 -1e0
 th_2_85 absp_2_85 1e0
 th_2_85 absm_2_85 -1e0
 da_2_85 dda_2_84 1e0
 da_2_85 dth_2_85 1.382309853962949e-6
 da_2_85 dda_2_85 -1e0
 t_2_85 COST 1e0
 t_2_85 absp_2_85 -1e0
 t_2_85 absm_2_85 -1e0
 th_2_86 dth_2_85 1e0
 th_2_86 dth_2_86 -1e0
 th_2_86 absp_2_86 1e0
 th_2_86 absm_2_86 -1e0
 da_2_86 dda_2_85 1e0
 da_2_86 dth_2_86 1.382309853962949e-6
 da_2_86 dda_2_86 -1e0
 t_2_86 COST 1e0
 t_2_86 absp_2_86 -1e0
 t_2_86 absm_2_86 -1e0
 th_2_87 dth_2_86 1e0
 th_2_87 dth_2_87 -1e0
 th_2_87 absp_2_87 1e0
 th_2_87 absm_2_87 -1e0
 da_2_87 dda_2_86 1e0
 da_2_87 dth_2_87 1.382309853962949e-6
 da_2_87 dda_2_87 -1e0
 t_2_87 COST 1e0
 t_2_87 absp_2_87 -1e0
 t_2_87 absm_2_87 -1e0
 th_2_88 dth_2_87 1e0
 th_2_88 dth_2_88 -1e0
 th_2_88 absp_2_88 1e0
 th_2_88 absm_2_88 -1e0
 da_2_88 dda_2_87 1e0
 da_2_88 dth_2_88 1.382309853962949e-6
 da_2_88 dda_2_88 -1e0
 t_2_88 COST 1e0
 t_2_88 absp_2_88 -1e0
 t_2_88 absm_2_88 -1e0
 th_2_89 dth_2_88 1e0
 th_2_89 dth_2_89 -1e0
 th_2_89 absp_2_89 1e0
 th_2_89 absm_2_89 -1e0
 da_2_89 dda_2_88 1e0
 da_2_89 dth_2_89 1.382309853962949e-6
 da_2_89 dda_2_89 -1e0
 t_2_89 COST 1e0
 t_2_89 absp_2_89 -1e0
 t_2_89 absm_2_89 -1e0
 th_2_90 dth_2_89 1e0
 th_2_90 dth_2_90 -1e0
 th_2_90 absp_2_90 1e0
 th_2_90 absm_2_90 -1e0
 da_2_90 dda_2_89 1e0
 da_2_90 dth_2_90 1.382309853962949e-6
 da_2_90 dda_2_90 -1e0
 t_2_90 COST 1e0
 t_2_90 absp_2_90 -1e0
 t_2_90 absm_2_90 -1e0
 th_2_91 dth_2_90 1e0
 th_2_91 dth_2_91 -1e0
 th_2_91 absp_2_91 1e0
 th_2_91 absm_2_91 -1e0
 da_2_91 dda_2_90 1e0
 da_2_91 dth_2_91 1.382309853962949e-6
 da_2_91 dda_2_91 -1e0
 t_2_91 COST 1e0
 t_2_91 absp_2_91 -1e0
 t_2_91 absm_2_91 -1e0
 th_2_92 dth_2_91 1e0
 th_2_92 dth_2_92 -1e0
 th_2_92 absp_2_92 1e0
 th_2_92 absm_2_92 -1e0
 da_2_92 dda_2_91 1e0
 da_2_92 dth_2_92 1.382309853962949e-6
 da_2_92 dda_2_92 -1e0
 t_2_92 COST 1e0
 t_2_92 absp_2_92 -1e0
 t_2_92 absm_2_92 -1e0
 th_2_93 dth_2_92 1e0
 th_2_93 dth_2_93 -1e0
 th_2_93 absp_2_93 1e0
 th_2_93 absm_2_93 -1e0
 da_2_93 dda_2_92 1e0
 da_2_93 dth_2_93 1.382309853962949e-6
 da_2_93 dda_2_93 -1e0
 t_2_93 COST 1e0
 t_2_93 absp_2_93 -1e0
 t_2_93 absm_2_93 -1e0
 th_2_94 dth_2_93 1e0
 th_2_94 dth_2_94 -1e0
 th_2_94 absp_2_94 1e0
 th_2_94 absm_2_94 -1e0
 da_2_94 dda_2_93 1e0
 da_2_94 dth_2_94 1.382309853962949e-6
 da_2_94 dda_2_94 -1e0
 t_2_94 COST 1e0
 t_2_94 absp_2_94 -1e0
 t_2_94 absm_2_94 -1e0
 th_2_95 dth_2_94 1e0
 th_2_95 dth_2_95 -1e0
 th_2_95 absp_2_95 1e0
 th_2_95 absm_2_95 -1e0
 da_2_95 dda_2_94 1e0
 da_2_95 dth_2_95 1.382309853962949e-6
 da_2_95 dda_2_95 -1e0
 t_2_95 COST 1e0
 t_2_95 absp_2_95 -1e0
 t_2_95 absm_2_95 -1e0
 th_2_96 dth_2_95 1e0
 th_2_96 dth_2_96 -1e0
 th_2_96 absp_2_96 1e0
 th_2_96 absm_2_96 -1e0
 da_2_96 dda_2_95 1e0
 da_2_96 dth_2_96 1.382309853962949e-6
 da_2_96 dda_2_96 -1e0
 t_2_96 COST 1e0
 t_2_96 absp_2_96 -1e0
 t_2_96 absm_2_96 -1e0
 th_2_97 dth_2_96 1e0
 th_2_97 dth_2_97 -1e0
 th_2_97 absp_2_97 1e0
 th_2_97 absm_2_97 -1e0
 da_2_97 dda_2_96 1e0
 da_2_97 dth_2_97 1.382309853962949e-6
 da_2_97 dda_2_97 -1e0
 t_2_97 COST 1e0
 t_2_97 absp_2_97 -1e0
 t_2_97 absm_2_97 -1e0
 th_2_98 dth_2_97 1e0
 th_2_98 dth_2_98 -1e0
 th_2_98 absp_2_98 1e0
 th_2_98 absm_2_98 -1e0
 da_2_98 dda_2_97 1e0
 da_2_98 dth_2_98 1.382309853962949e-6
 da_2_98 dda_2_98 -1e0
 t_2_98 COST 1e0
 t_2_98 absp_2_98 -1e0
 t_2_98 absm_2_98 -1e0
 th_2_99 dth_2_98 1e0
 th_2_99 dth_2_99 -1e0
 th_2_99 absp_2_99 1e0
 th_2_99 absm_2_99 -1e0
 da_2_99 dda_2_98 1e0
 da_2_99 dth_2_99 1.382309853962949e-6
 da_2_99 dda_2_99 -1e0
 t_2_99 COST 1e0
 t_2_99 absp_2_99 -1e0
 t_2_99 absm_2_99 -1e0
 th_2_100 dth_2_99 1e0
 th_2_100 dth_2_100 -1e0
 th_2_100 absp_2_100 1e0
 th_2_100 absm_2_100 -1e0
 da_2_100 dda_2_99 1e0
 da_2_100 dth_2_100 1.382309853962949e-6
 da_2_100 dda_2_100 -1e0
 t_2_100 COST 1e0
 t_2_100 absp_2_100 -1e0
 t_2_100 absm_2_100 -1e0
 th_2_101 dth_2_100 1e0
 th_2_101 dth_2_101 -1e0
 th_2_101 absp_2_101 1e0
 th_2_101 absm_2_101 -1e0
 da_2_101 dda_2_100 1e0
 da_2_101 dth_2_101 1.382309853962949e-6
 da_2_101 dda_2_101 -1e0
 t_2_101 COST 1e0
 t_2_101 absp_2_101 -1e0
 t_2_101 absm_2_101 -1e0
 th_2_102 dth_2_101 1e0
 th_2_102 dth_2_102 -1e0
 th_2_102 absp_2_102 1e0
 th_2_102 absm_2_102 -1e0
 da_2_102 dda_2_101 1e0
 da_2_102 dth_2_102 1.382309853962949e-6
 da_2_102 dda_2_102 -1e0
 t_2_102 COST 1e0
 t_2_102 absp_2_102 -1e0
 t_2_102 absm_2_102 -1e0
 th_2_103 dth_2_102 1e0
 th_2_103 dth_2_103 -1e0
 th_2_103 absp_2_103 1e0
 th_2_103 absm_2_103 -1e0
 da_2_103 dda_2_102 1e0
 da_2_103 dth_2_103 1.382309853962949e-6
 da_2_103 dda_2_103 -1e0
 t_2_103 COST 1e0
 t_2_103 absp_2_103 -1e0
 t_2_103 absm_2_103 -1e0
 th_2_104 dth_2_103 1e0
 th_2_104 dth_2_104 -1e0
 th_2_104 absp_2_104 1e0
 th_2_104 absm_2_104 -1e0
 da_2_104 dda_2_103 1e0
 da_2_104 dth_2_104 1.382309853962949e-6
 da_2_104 dda_2_104 -1e0
 t_2_104 COST 1e0
 t_2_104 absp_2_104 -1e0
 t_2_104 absm_2_104 -1e0
 th_2_105 dth_2_104 1e0
 th_2_105 dth_2_105 -1e0
 th_2_105 absp_2_105 1e0
 th_2_105 absm_2_105 -1e0
 da_2_105 dda_2_104 1e0
 da_2_105 dth_2_105 1.382309853962949e-6
 da_2_105 dda_2_105 -1e0
 t_2_105 COST 1e0
 t_2_105 absp_2_105 -1e0
 t_2_105 absm_2_105 -1e0
 th_2_106 dth_2_105 1e0
 th_2_106 dth_2_106 -1e0
 th_2_106 absp_2_106 1e0
 th_2_106 absm_2_106 -1e0
 da_2_106 dda_2_105 1e0
 da_2_106 dth_2_106 1.382309853962949e-6
 da_2_106 dda_2_106 -1e0
 t_2_106 COST 1e0
 t_2_106 absp_2_106 -1e0
 t_2_106 absm_2_106 -1e0
 th_2_107 dth_2_106 1e0
 th_2_107 dth_2_107 -1e0
 th_2_107 absp_2_107 1e0
 th_2_107 absm_2_107 -1e0
 da_2_107 dda_2_106 1e0
 da_2_107 dth_2_107 1.382309853962949e-6
 da_2_107 dda_2_107 -1e0
 t_2_107 COST 1e0
 t_2_107 absp_2_107 -1e0
 t_2_107 absm_2_107 -1e0
 th_2_108 dth_2_107 1e0
 th_2_108 dth_2_108 -1e0
 th_2_108 absp_2_108 1e0
 th_2_108 absm_2_108 -1e0
 da_2_108 dda_2_107 1e0
 da_2_108 dth_2_108 1.382309853962949e-6
 da_2_108 dda_2_108 -1e0
 t_2_108 COST 1e0
 t_2_108 absp_2_108 -1e0
 t_2_108 absm_2_108 -1e0
 th_2_109 dth_2_108 1e0
 th_2_109 dth_2_109 -1e0
 th_2_109 absp_2_109 1e0
 th_2_109 absm_2_109 -1e0
 da_2_109 dda_2_108 1e0
 da_2_109 dth_2_109 1.382309853962949e-6
 da_2_109 dda_2_109 -1e0
 t_2_109 COST 1e0
 t_2_109 absp_2_109 -1e0
 t_2_109 absm_2_109 -1e0
 th_2_110 dth_2_109 1e0
 th_2_110 dth_2_110 -1e0
 th_2_110 absp_2_110 1e0
 th_2_110 absm_2_110 -1e0
 da_2_110 dda_2_109 1e0
 da_2_110 dth_2_110 1.382309853962949e-6
 da_2_110 dda_2_110 -1e0
 t_2_110 COST 1e0
 t_2_110 absp_2_110 -1e0
 t_2_110 absm_2_110 -1e0
 th_2_111 dth_2_110 1e0
 th_2_111 dth_2_111 -1e0
 th_2_111 absp_2_111 1e0
 th_2_111 absm_2_111 -1e0
 da_2_111 dda_2_110 1e0
 da_2_111 dth_2_111 1.382309853962949e-6
 da_2_111 dda_2_111 -1e0
 t_2_111 COST 1e0
 t_2_111 absp_2_111 -1e0
 t_2_111 absm_2_111 -1e0
 th_2_112 dth_2_111 1e0
 th_2_112 dth_2_112 -1e0
 th_2_112 absp_2_112 1e0
 th_2_112 absm_2_112 -1e0
 da_2_112 dda_2_111 1e0
 da_2_112 dth_2_112 1.382309853962949e-6
 da_2_112 dda_2_112 -1e0
 t_2_112 COST 1e0
 t_2_112 absp_2_112 -1e0
 t_2_112 absm_2_112 -1e0
 th_2_113 dth_2_112 1e0
 th_2_113 dth_2_113 -1e0
 th_2_113 absp_2_113 1e0
 th_2_113 absm_2_113 -1e0
 da_2_113 dda_2_112 1e0
 da_2_113 dth_2_113 1.382309853962949e-6
 da_2_113 dda_2_113 -1e0
 t_2_113 COST 1e0
 t_2_113 absp_2_113 -1e0
 t_2_113 absm_2_113 -1e0
 th_2_114 dth_2_113 1e0
 th_2_114 dth_2_114 -1e0
 th_2_114 absp_2_114 1e0
 th_2_114 absm_2_114 -1e0
 da_2_114 dda_2_113 1e0
 da_2_114 dth_2_114 1.382309853962949e-6
 da_2_114 dda_2_114 -1e0
 t_2_114 COST 1e0
 t_2_114 absp_2_114 -1e0
 t_2_114 absm_2_114 -1e0
 th_2_115 dth_2_114 1e0
 th_2_115 dth_2_115 -1e0
 th_2_115 absp_2_115 1e0
 th_2_115 absm_2_115 -1e0
 da_2_115 dda_2_114 1e0
 da_2_115 dth_2_115 1.382309853962949e-6
 da_2_115 dda_2_115 -1e0
 t_2_115 COST 1e0
 t_2_115 absp_2_115 -1e0
 t_2_115 absm_2_115 -1e0
 th_2_116 dth_2_115 1e0
 th_2_116 dth_2_116 -1e0
 th_2_116 absp_2_116 1e0
 th_2_116 absm_2_116 -1e0
 da_2_116 dda_2_115 1e0
 da_2_116 dth_2_116 1.382309853962949e-6
 da_2_116 dda_2_116 -1e0
 t_2_116 COST 1e0
 t_2_116 absp_2_116 -1e0
 t_2_116 absm_2_116 -1e0
 th_2_117 dth_2_116 1e0
 th_2_117 dth_2_117 -1e0
 th_2_117 absp_2_117 1e0
 th_2_117 absm_2_117 -1e0
 da_2_117 dda_2_116 1e0
 da_2_117 dth_2_117 1.382309853962949e-6
 da_2_117 dda_2_117 -1e0
 t_2_117 COST 1e0
 t_2_117 absp_2_117 -1e0
 t_2_117 absm_2_117 -1e0
 th_2_118 dth_2_117 1e0
 th_2_118 dth_2_118 -1e0
 th_2_118 absp_2_118 1e0
 th_2_118 absm_2_118 -1e0
 da_2_118 dda_2_117 1e0
 da_2_118 dth_2_118 1.382309853962949e-6
 da_2_118 dda_2_118 -1e0
 t_2_118 COST 1e0
 t_2_118 absp_2_118 -1e0
 t_2_118 absm_2_118 -1e0
 th_2_119 dth_2_118 1e0
 th_2_119 dth_2_119 -1e0
 th_2_119 absp_2_119 1e0
 th_2_119 absm_2_119 -1e0
 da_2_119 dda_2_118 1e0
 da_2_119 dth_2_119 1.382309853962949e-6
 da_2_119 dda_2_119 -1e0
 t_2_119 COST 1e0
 t_2_119 absp_2_119 -1e0
 t_2_119 absm_2_119 -1e0
 th_2_120 dth_2_119 1e0
 th_2_120 dth_2_120 -1e0
 th_2_120 absp_2_120 1e0
 th_2_120 absm_2_120 -1e0
 da_2_120 dda_2_119 1e0
 da_2_120 dth_2_120 1.382309853962949e-6
 da_2_120 dda_2_120 -1e0
 t_2_120 COST 1e0
 t_2_120 absp_2_120 -1e0
 t_2_120 absm_2_120 -1e0
 th_2_121 dth_2_120 1e0
 th_2_121 dth_2_121 -1e0
 th_2_121 absp_2_121 1e0
 th_2_121 absm_2_121 -1e0
 da_2_121 dda_2_120 1e0
 da_2_121 dth_2_121 1.382309853962949e-6
 da_2_121 dda_2_121 -1e0
 t_2_121 COST 1e0
 t_2_121 absp_2_121 -1e0
 t_2_121 absm_2_121 -1e0
 th_2_122 dth_2_121 1e0
 th_2_122 dth_2_122 -1e0
 th_2_122 absp_2_122 1e0
 th_2_122 absm_2_122 -1e0
 da_2_122 dda_2_121 1e0
 da_2_122 dth_2_122 1.382309853962949e-6
 da_2_122 dda_2_122 -1e0
 t_2_122 COST 1e0
 t_2_122 absp_2_122 -1e0
 t_2_122 absm_2_122 -1e0
 th_2_123 dth_2_122 1e0
 th_2_123 dth_2_123 -1e0
 th_2_123 absp_2_123 1e0
 th_2_123 absm_2_123 -1e0
 da_2_123 dda_2_122 1e0
 da_2_123 dth_2_123 1.382309853962949e-6
 da_2_123 dda_2_123 -1e0
 t_2_123 COST 1e0
 t_2_123 absp_2_123 -1e0
 t_2_123 absm_2_123 -1e0
 th_2_124 dth_2_123 1e0
 th_2_124 dth_2_124 -1e0
 th_2_124 absp_2_124 1e0
 th_2_124 absm_2_124 -1e0
 da_2_124 dda_2_123 1e0
 da_2_124 dth_2_124 1.382309853962949e-6
 da_2_124 dda_2_124 -1e0
 t_2_124 COST 1e0
 t_2_124 absp_2_124 -1e0
 t_2_124 absm_2_124 -1e0
 th_2_125 dth_2_124 1e0
 th_2_125 dth_2_125 -1e0
 th_2_125 absp_2_125 1e0
 th_2_125 absm_2_125 -1e0
 da_2_125 dda_2_124 1e0
 da_2_125 dth_2_125 1.382309853962949e-6
 da_2_125 dda_2_125 -1e0
 t_2_125 COST 1e0
 t_2_125 absp_2_125 -1e0
 t_2_125 absm_2_125 -1e0
 th_2_126 dth_2_125 1e0
 th_2_126 dth_2_126 -1e0
 th_2_126 absp_2_126 1e0
 th_2_126 absm_2_126 -1e0
 da_2_126 dda_2_125 1e0
 da_2_126 dth_2_126 1.382309853962949e-6
 da_2_126 dda_2_126 -1e0
 t_2_126 COST 1e0
 t_2_126 absp_2_126 -1e0
 t_2_126 absm_2_126 -1e0
 th_2_127 dth_2_126 1e0
 th_2_127 dth_2_127 -1e0
 th_2_127 absp_2_127 1e0
 th_2_127 absm_2_127 -1e0
 da_2_127 dda_2_126 1e0
 da_2_127 dth_2_127 1.382309853962949e-6
 da_2_127 dda_2_127 -1e0
 t_2_127 COST 1e0
 t_2_127 absp_2_127 -1e0
 t_2_127 absm_2_127 -1e0
 th_2_128 dth_2_127 1e0
 th_2_128 dth_2_128 -1e0
 th_2_128 absp_2_128 1e0
 th_2_128 absm_2_128 -1e0
 da_2_128 dda_2_127 1e0
 da_2_128 dth_2_128 1.382309853962949e-6
 da_2_128 dda_2_128 -1e0
 t_2_128 COST 1e0
 t_2_128 absp_2_128 -1e0
 t_2_128 absm_2_128 -1e0
 th_2_129 dth_2_128 1e0
 th_2_129 dth_2_129 -1e0
 th_2_129 absp_2_129 1e0
 th_2_129 absm_2_129 -1e0
 da_2_129 dda_2_128 1e0
 da_2_129 dth_2_129 1.382309853962949e-6
 da_2_129 dda_2_129 -1e0
 t_2_129 COST 1e0
 t_2_129 absp_2_129 -1e0
 t_2_129 absm_2_129 -1e0
 th_2_130 dth_2_129 1e0
 th_2_130 dth_2_130 -1e0
 th_2_130 absp_2_130 1e0
 th_2_130 absm_2_130 -1e0
 da_2_130 dda_2_129 1e0
 da_2_130 dth_2_130 1.382309853962949e-6
 da_2_130 dda_2_130 -1e0
 t_2_130 COST 1e0
 t_2_130 absp_2_130 -1e0
 t_2_130 absm_2_130 -1e0
 th_2_131 dth_2_130 1e0
 th_2_131 dth_2_131 -1e0
 th_2_131 absp_2_131 1e0
 th_2_131 absm_2_131 -1e0
 da_2_131 dda_2_130 1e0
 da_2_131 dth_2_131 1.382309853962949e-6
 da_2_131 dda_2_131 -1e0
 t_2_131 COST 1e0
 t_2_131 absp_2_131 -1e0
 t_2_131 absm_2_131 -1e0
 th_2_132 dth_2_131 1e0
 th_2_132 dth_2_132 -1e0
 th_2_132 absp_2_132 1e0
 th_2_132 absm_2_132 -1e0
 da_2_132 dda_2_131 1e0
 da_2_132 dth_2_132 1.382309853962949e-6
 da_2_132 dda_2_132 -1e0
 t_2_132 COST 1e0
 t_2_132 absp_2_132 -1e0
 t_2_132 absm_2_132 -1e0
 th_2_133 dth_2_132 1e0
 th_2_133 dth_2_133 -1e0
 th_2_133 absp_2_133 1e0
 th_2_133 absm_2_133 -1e0
 da_2_133 dda_2_132 1e0
 da_2_133 dth_2_133 1.382309853962949e-6
 da_2_133 dda_2_133 -1e0
 t_2_133 COST 1e0
 t_2_133 absp_2_133 -1e0
 t_2_133 absm_2_133 -1e0
 th_2_134 dth_2_133 1e0
 th_2_134 dth_2_134 -1e0
 th_2_134 absp_2_134 1e0
 th_2_134 absm_2_134 -1e0
 da_2_134 dda_2_133 1e0
 da_2_134 dth_2_134 1.382309853962949e-6
 da_2_134 dda_2_134 -1e0
 t_2_134 COST 1e0
 t_2_134 absp_2_134 -1e0
 t_2_134 absm_2_134 -1e0
 th_2_135 dth_2_134 1e0
 th_2_135 dth_2_135 -1e0
 th_2_135 absp_2_135 1e0
 th_2_135 absm_2_135 -1e0
 da_2_135 dda_2_134 1e0
 da_2_135 dth_2_135 1.382309853962949e-6
 da_2_135 dda_2_135 -1e0
 t_2_135 COST 1e0
 t_2_135 absp_2_135 -1e0
 t_2_135 absm_2_135 -1e0
 th_2_136 dth_2_135 1e0
 th_2_136 dth_2_136 -1e0
 th_2_136 absp_2_136 1e0
 th_2_136 absm_2_136 -1e0
 da_2_136 dda_2_135 1e0
 da_2_136 dth_2_136 1.382309853962949e-6
 da_2_136 dda_2_136 -1e0
 t_2_136 COST 1e0
 t_2_136 absp_2_136 -1e0
 t_2_136 absm_2_136 -1e0
 th_2_137 dth_2_136 1e0
 th_2_137 dth_2_137 -1e0
 th_2_137 absp_2_137 1e0
 th_2_137 absm_2_137 -1e0
 da_2_137 dda_2_136 1e0
 da_2_137 dth_2_137 1.382309853962949e-6
 da_2_137 dda_2_137 -1e0
 t_2_137 COST 1e0
 t_2_137 absp_2_137 -1e0
 t_2_137 absm_2_137 -1e0
 th_2_138 dth_2_137 1e0
 th_2_138 dth_2_138 -1e0
 th_2_138 absp_2_138 1e0
 th_2_138 absm_2_138 -1e0
 da_2_138 dda_2_137 1e0
 da_2_138 dth_2_138 1.382309853962949e-6
 da_2_138 dda_2_138 -1e0
 t_2_138 COST 1e0
 t_2_138 absp_2_138 -1e0
 t_2_138 absm_2_138 -1e0
 th_2_139 dth_2_138 1e0
 th_2_139 dth_2_139 -1e0
 th_2_139 absp_2_139 1e0
 th_2_139 absm_2_139 -1e0
 da_2_139 dda_2_138 1e0
 da_2_139 dth_2_139 1.382309853962949e-6
 da_2_139 dda_2_139 -1e0
 t_2_139 COST 1e0
 t_2_139 absp_2_139 -1e0
 t_2_139 absm_2_139 -1e0
 th_2_140 dth_2_139 1e0
 th_2_140 dth_2_140 -1e0
 th_2_140 absp_2_140 1e0
 th_2_140 absm_2_140 -1e0
 da_2_140 dda_2_139 1e0
 da_2_140 dth_2_140 1.382309853962949e-6
 da_2_140 dda_2_140 -1e0
 t_2_140 COST 1e0
 t_2_140 absp_2_140 -1e0
 t_2_140 absm_2_140 -1e0
 th_2_141 dth_2_140 1e0
 th_2_141 dth_2_141 -1e0
 th_2_141 absp_2_141 1e0
 th_2_141 absm_2_141 -1e0
 da_2_141 dda_2_140 1e0
 da_2_141 dth_2_141 1.382309853962949e-6
 da_2_141 dda_2_141 -1e0
 t_2_141 COST 1e0
 t_2_141 absp_2_141 -1e0
 t_2_141 absm_2_141 -1e0
 th_2_142 dth_2_141 1e0
 th_2_142 dth_2_142 -1e0
 th_2_142 absp_2_142 1e0
 th_2_142 absm_2_142 -1e0
 da_2_142 dda_2_141 1e0
 da_2_142 dth_2_142 1.382309853962949e-6
 da_2_142 dda_2_142 -1e0
 t_2_142 COST 1e0
 t_2_142 absp_2_142 -1e0
 t_2_142 absm_2_142 -1e0
 th_2_143 dth_2_142 1e0
 th_2_143 dth_2_143 -1e0
 th_2_143 absp_2_143 1e0
 th_2_143 absm_2_143 -1e0
 da_2_143 dda_2_142 1e0
 da_2_143 dth_2_143 1.382309853962949e-6
 da_2_143 dda_2_143 -1e0
 t_2_143 COST 1e0
 t_2_143 absp_2_143 -1e0
 t_2_143 absm_2_143 -1e0
 th_2_144 dth_2_143 1e0
 th_2_144 dth_2_144 -1e0
 th_2_144 absp_2_144 1e0
 th_2_144 absm_2_144 -1e0
 da_2_144 dda_2_143 1e0
 da_2_144 dth_2_144 1.382309853962949e-6
 da_2_144 dda_2_144 -1e0
 t_2_144 COST 1e0
 t_2_144 absp_2_144 -1e0
 t_2_144 absm_2_144 -1e0
 th_2_145 dth_2_144 1e0
 th_2_145 dth_2_145 -1e0
 th_2_145 absp_2_145 1e0
 th_2_145 absm_2_145 -1e0
 da_2_145 dda_2_144 1e0
 da_2_145 dth_2_145 1.382309853962949e-6
 da_2_145 dda_2_145 -1e0
 t_2_145 COST 1e0
 t_2_145 absp_2_145 -1e0
 t_2_145 absm_2_145 -1e0
 th_2_146 dth_2_145 1e0
 th_2_146 dth_2_146 -1e0
 th_2_146 absp_2_146 1e0
 th_2_146 absm_2_146 -1e0
 da_2_146 dda_2_145 1e0
 da_2_146 dth_2_146 1.382309853962949e-6
 da_2_146 dda_2_146 -1e0
 t_2_146 COST 1e0
 t_2_146 absp_2_146 -1e0
 t_2_146 absm_2_146 -1e0
 th_2_147 dth_2_146 1e0
 th_2_147 dth_2_147 -1e0
 th_2_147 absp_2_147 1e0
 th_2_147 absm_2_147 -1e0
 da_2_147 dda_2_146 1e0
 da_2_147 dth_2_147 1.382309853962949e-6
 da_2_147 dda_2_147 -1e0
 t_2_147 COST 1e0
 t_2_147 absp_2_147 -1e0
 t_2_147 absm_2_147 -1e0
 th_2_148 dth_2_147 1e0
 th_2_148 dth_2_148 -1e0
 th_2_148 absp_2_148 1e0
 th_2_148 absm_2_148 -1e0
 da_2_148 dda_2_147 1e0
 da_2_148 dth_2_148 1.382309853962949e-6
 da_2_148 dda_2_148 -1e0
 t_2_148 COST 1e0
 t_2_148 absp_2_148 -1e0
 t_2_148 absm_2_148 -1e0
 th_2_149 dth_2_148 1e0
 th_2_149 dth_2_149 -1e0
 th_2_149 absp_2_149 1e0
 th_2_149 absm_2_149 -1e0
 da_2_149 dda_2_148 1e0
 da_2_149 dth_2_149 1.382309853962949e-6
 da_2_149 dda_2_149 -1e0
 t_2_149 COST 1e0
 t_2_149 absp_2_149 -1e0
 t_2_149 absm_2_149 -1e0
 th_2_150 dth_2_149 1e0
 th_2_150 dth_2_150 -1e0
 th_2_150 absp_2_150 1e0
 th_2_150 absm_2_150 -1e0
 da_2_150 dda_2_149 1e0
 da_2_150 dth_2_150 1.382309853962949e-6
 da_2_150 dda_2_150 -1e0
 t_2_150 COST 1e0
 t_2_150 absp_2_150 -1e0
 t_2_150 absm_2_150 -1e0
 th_2_151 dth_2_150 1e0
 th_2_151 dth_2_151 -1e0
 th_2_151 absp_2_151 1e0
 th_2_151 absm_2_151 -1e0
 da_2_151 dda_2_150 1e0
 da_2_151 dth_2_151 1.382309853962949e-6
 da_2_151 dda_2_151 -1e0
 t_2_151 COST 1e0
 t_2_151 absp_2_151 -1e0
 t_2_151 absm_2_151 -1e0
 th_2_152 dth_2_151 1e0
 th_2_152 dth_2_152 -1e0
 th_2_152 absp_2_152 1e0
 th_2_152 absm_2_152 -1e0
 da_2_152 dda_2_151 1e0
 da_2_152 dth_2_152 1.382309853962949e-6
 da_2_152 dda_2_152 -1e0
 t_2_152 COST 1e0
 t_2_152 absp_2_152 -1e0
 t_2_152 absm_2_152 -1e0
 th_2_153 dth_2_152 1e0
 th_2_153 dth_2_153 -1e0
 th_2_153 absp_2_153 1e0
 th_2_153 absm_2_153 -1e0
 da_2_153 dda_2_152 1e0
 da_2_153 dth_2_153 1.382309853962949e-6
 da_2_153 dda_2_153 -1e0
 t_2_153 COST 1e0
 t_2_153 absp_2_153 -1e0
 t_2_153 absm_2_153 -1e0
 th_2_154 dth_2_153 1e0
 th_2_154 dth_2_154 -1e0
 th_2_154 absp_2_154 1e0
 th_2_154 absm_2_154 -1e0
 da_2_154 dda_2_153 1e0
 da_2_154 dth_2_154 1.382309853962949e-6
 da_2_154 dda_2_154 -1e0
 t_2_154 COST 1e0
 t_2_154 absp_2_154 -1e0
 t_2_154 absm_2_154 -1e0
 th_2_155 dth_2_154 1e0
 th_2_155 dth_2_155 -1e0
 th_2_155 absp_2_155 1e0
 th_2_155 absm_2_155 -1e0
 da_2_155 dda_2_154 1e0
 da_2_155 dth_2_155 1.382309853962949e-6
 da_2_155 dda_2_155 -1e0
 t_2_155 COST 1e0
 t_2_155 absp_2_155 -1e0
 t_2_155 absm_2_155 -1e0
 th_2_156 dth_2_155 1e0
 th_2_156 dth_2_156 -1e0
 th_2_156 absp_2_156 1e0
 th_2_156 absm_2_156 -1e0
 da_2_156 dda_2_155 1e0
 da_2_156 dth_2_156 1.382309853962949e-6
 da_2_156 dda_2_156 -1e0
 t_2_156 COST 1e0
 t_2_156 absp_2_156 -1e0
 t_2_156 absm_2_156 -1e0
 th_2_157 dth_2_156 1e0
 th_2_157 dth_2_157 -1e0
 th_2_157 absp_2_157 1e0
 th_2_157 absm_2_157 -1e0
 da_2_157 dda_2_156 1e0
 da_2_157 dth_2_157 1.382309853962949e-6
 da_2_157 dda_2_157 -1e0
 t_2_157 COST 1e0
 t_2_157 absp_2_157 -1e0
 t_2_157 absm_2_157 -1e0
 th_2_158 dth_2_157 1e0
 th_2_158 dth_2_158 -1e0
 th_2_158 absp_2_158 1e0
 th_2_158 absm_2_158 -1e0
 da_2_158 dda_2_157 1e0
 da_2_158 dth_2_158 1.382309853962949e-6
 da_2_158 dda_2_158 -1e0
 t_2_158 COST 1e0
 t_2_158 absp_2_158 -1e0
 t_2_158 absm_2_158 -1e0
 th_2_159 dth_2_158 1e0
 th_2_159 dth_2_159 -1e0
 th_2_159 absp_2_159 1e0
 th_2_159 absm_2_159 -1e0
 da_2_159 dda_2_158 1e0
 da_2_159 dth_2_159 1.382309853962949e-6
 da_2_159 dda_2_159 -1e0
 t_2_159 COST 1e0
 t_2_159 absp_2_159 -1e0
 t_2_159 absm_2_159 -1e0
 th_2_160 dth_2_159 1e0
 th_2_160 dth_2_160 -1e0
 th_2_160 absp_2_160 1e0
 th_2_160 absm_2_160 -1e0
 da_2_160 dda_2_159 1e0
 da_2_160 dth_2_160 1.382309853962949e-6
 da_2_160 dda_2_160 -1e0
 t_2_160 COST 1e0
 t_2_160 absp_2_160 -1e0
 t_2_160 absm_2_160 -1e0
 th_2_161 dth_2_160 1e0
 th_2_161 dth_2_161 -1e0
 th_2_161 absp_2_161 1e0
 th_2_161 absm_2_161 -1e0
 da_2_161 dda_2_160 1e0
 da_2_161 dth_2_161 1.382309853962949e-6
 da_2_161 dda_2_161 -1e0
 t_2_161 COST 1e0
 t_2_161 absp_2_161 -1e0
 t_2_161 absm_2_161 -1e0
 th_2_162 dth_2_161 1e0
 th_2_162 dth_2_162 -1e0
 th_2_162 absp_2_162 1e0
 th_2_162 absm_2_162 -1e0
 da_2_162 dda_2_161 1e0
 da_2_162 dth_2_162 1.382309853962949e-6
 da_2_162 dda_2_162 -1e0
 t_2_162 COST 1e0
 t_2_162 absp_2_162 -1e0
 t_2_162 absm_2_162 -1e0
 th_2_163 dth_2_162 1e0
 th_2_163 dth_2_163 -1e0
 th_2_163 absp_2_163 1e0
 th_2_163 absm_2_163 -1e0
 da_2_163 dda_2_162 1e0
 da_2_163 dth_2_163 1.382309853962949e-6
 da_2_163 dda_2_163 -1e0
 t_2_163 COST 1e0
 t_2_163 absp_2_163 -1e0
 t_2_163 absm_2_163 -1e0
 th_2_164 dth_2_163 1e0
 th_2_164 dth_2_164 -1e0
 th_2_164 absp_2_164 1e0
 th_2_164 absm_2_164 -1e0
 da_2_164 dda_2_163 1e0
 da_2_164 dth_2_164 1.382309853962949e-6
 da_2_164 dda_2_164 -1e0
 t_2_164 COST 1e0
 t_2_164 absp_2_164 -1e0
 t_2_164 absm_2_164 -1e0
 th_2_165 dth_2_164 1e0
 th_2_165 dth_2_165 -1e0
 th_2_165 absp_2_165 1e0
 th_2_165 absm_2_165 -1e0
 da_2_165 dda_2_164 1e0
 da_2_165 dth_2_165 1.382309853962949e-6
 da_2_165 dda_2_165 -1e0
 t_2_165 COST 1e0
 t_2_165 absp_2_165 -1e0
 t_2_165 absm_2_165 -1e0
 th_2_166 dth_2_165 1e0
 th_2_166 dth_2_166 -1e0
 th_2_166 absp_2_166 1e0
 th_2_166 absm_2_166 -1e0
 da_2_166 dda_2_165 1e0
 da_2_166 dth_2_166 1.382309853962949e-6
 da_2_166 dda_2_166 -1e0
 t_2_166 COST 1e0
 t_2_166 absp_2_166 -1e0
 t_2_166 absm_2_166 -1e0
 th_2_167 dth_2_166 1e0
 th_2_167 dth_2_167 -1e0
 th_2_167 absp_2_167 1e0
 th_2_167 absm_2_167 -1e0
 da_2_167 dda_2_166 1e0
 da_2_167 dth_2_167 1.382309853962949e-6
 da_2_167 dda_2_167 -1e0
 t_2_167 COST 1e0
 t_2_167 absp_2_167 -1e0
 t_2_167 absm_2_167 -1e0
 th_2_168 dth_2_167 1e0
 th_2_168 dth_2_168 -1e0
 th_2_168 absp_2_168 1e0
 th_2_168 absm_2_168 -1e0
 da_2_168 dda_2_167 1e0
 da_2_168 dth_2_168 1.382309853962949e-6
 da_2_168 dda_2_168 -1e0
 t_2_168 COST 1e0
 t_2_168 absp_2_168 -1e0
 t_2_168 absm_2_168 -1e0
 th_2_169 dth_2_168 1e0
 th_2_169 dth_2_169 -1e0
 th_2_169 absp_2_169 1e0
 th_2_169 absm_2_169 -1e0
 da_2_169 dda_2_168 1e0
 da_2_169 dth_2_169 1.382309853962949e-6
 da_2_169 dda_2_169 -1e0
 t_2_169 COST 1e0
 t_2_169 absp_2_169 -1e0
 t_2_169 absm_2_169 -1e0
 th_2_170 dth_2_169 1e0
 th_2_170 dth_2_170 -1e0
 th_2_170 absp_2_170 1e0
 th_2_170 absm_2_170 -1e0
 da_2_170 dda_2_169 1e0
 da_2_170 dth_2_170 1.382309853962949e-6
 da_2_170 dda_2_170 -1e0
 t_2_170 COST 1e0
 t_2_170 absp_2_170 -1e0
 t_2_170 absm_2_170 -1e0
 th_2_171 dth_2_170 1e0
 th_2_171 dth_2_171 -1e0
 th_2_171 absp_2_171 1e0
 th_2_171 absm_2_171 -1e0
 da_2_171 dda_2_170 1e0
 da_2_171 dth_2_171 1.382309853962949e-6
 da_2_171 dda_2_171 -1e0
 t_2_171 COST 1e0
 t_2_171 absp_2_171 -1e0
 t_2_171 absm_2_171 -1e0
 th_2_172 dth_2_171 1e0
 th_2_172 dth_2_172 -1e0
 th_2_172 absp_2_172 1e0
 th_2_172 absm_2_172 -1e0
 da_2_172 dda_2_171 1e0
 da_2_172 dth_2_172 1.382309853962949e-6
 da_2_172 dda_2_172 -1e0
 t_2_172 COST 1e0
 t_2_172 absp_2_172 -1e0
 t_2_172 absm_2_172 -1e0
 th_2_173 dth_2_172 1e0
 th_2_173 dth_2_173 -1e0
 th_2_173 absp_2_173 1e0
 th_2_173 absm_2_173 -1e0
 da_2_173 dda_2_172 1e0
 da_2_173 dth_2_173 1.382309853962949e-6
 da_2_173 dda_2_173 -1e0
 t_2_173 COST 1e0
 t_2_173 absp_2_173 -1e0
 t_2_173 absm_2_173 -1e0
 th_2_174 dth_2_173 1e0
 th_2_174 dth_2_174 -1e0
 th_2_174 absp_2_174 1e0
 th_2_174 absm_2_174 -1e0
 da_2_174 dda_2_173 1e0
 da_2_174 dth_2_174 1.382309853962949e-6
 da_2_174 dda_2_174 -1e0
 t_2_174 COST 1e0
 t_2_174 absp_2_174 -1e0
 t_2_174 absm_2_174 -1e0
 th_2_175 dth_2_174 1e0
 th_2_175 dth_2_175 -1e0
 th_2_175 absp_2_175 1e0
 th_2_175 absm_2_175 -1e0
 da_2_175 dda_2_174 1e0
 da_2_175 dth_2_175 1.382309853962949e-6
 da_2_175 dda_2_175 -1e0
 t_2_175 COST 1e0
 t_2_175 absp_2_175 -1e0
 t_2_175 absm_2_175 -1e0
 th_2_176 dth_2_175 1e0
 th_2_176 dth_2_176 -1e0
 th_2_176 absp_2_176 1e0
 th_2_176 absm_2_176 -1e0
 da_2_176 dda_2_175 1e0
 da_2_176 dth_2_176 1.382309853962949e-6
 da_2_176 dda_2_176 -1e0
 t_2_176 COST 1e0
 t_2_176 absp_2_176 -1e0
 t_2_176 absm_2_176 -1e0
 th_2_177 dth_2_176 1e0
 th_2_177 dth_2_177 -1e0
 th_2_177 absp_2_177 1e0
 th_2_177 absm_2_177 -1e0
 da_2_177 dda_2_176 1e0
 da_2_177 dth_2_177 1.382309853962949e-6
 da_2_177 dda_2_177 -1e0
 t_2_177 COST 1e0
 t_2_177 absp_2_177 -1e0
 t_2_177 absm_2_177 -1e0
 th_2_178 dth_2_177 1e0
 th_2_178 dth_2_178 -1e0
 th_2_178 absp_2_178 1e0
 th_2_178 absm_2_178 -1e0
 da_2_178 dda_2_177 1e0
 da_2_178 dth_2_178 1.382309853962949e-6
 da_2_178 dda_2_178 -1e0
 t_2_178 COST 1e0
 t_2_178 absp_2_178 -1e0
 t_2_178 absm_2_178 -1e0
 th_2_179 dth_2_178 1e0
 th_2_179 dth_2_179 -1e0
 th_2_179 absp_2_179 1e0
 th_2_179 absm_2_179 -1e0
 da_2_179 dda_2_178 1e0
 da_2_179 dth_2_179 1.382309853962949e-6
 da_2_179 dda_2_179 -1e0
 t_2_179 COST 1e0
 t_2_179 absp_2_179 -1e0
 t_2_179 absm_2_179 -1e0
 th_2_180 dth_2_179 1e0
 th_2_180 dth_2_180 -1e0
 th_2_180 absp_2_180 1e0
 th_2_180 absm_2_180 -1e0
 da_2_180 dda_2_179 1e0
 da_2_180 dth_2_180 1.382309853962949e-6
 da_2_180 dda_2_180 -1e0
 t_2_180 COST 1e0
 t_2_180 absp_2_180 -1e0
 t_2_180 absm_2_180 -1e0
 th_2_181 dth_2_180 1e0
 th_2_181 dth_2_181 -1e0
 th_2_181 absp_2_181 1e0
 th_2_181 absm_2_181 -1e0
 da_2_181 dda_2_180 1e0
 da_2_181 dth_2_181 1.382309853962949e-6
 da_2_181 dda_2_181 -1e0
 t_2_181 COST 1e0
 t_2_181 absp_2_181 -1e0
 t_2_181 absm_2_181 -1e0
 th_2_182 dth_2_181 1e0
 th_2_182 dth_2_182 -1e0
 th_2_182 absp_2_182 1e0
 th_2_182 absm_2_182 -1e0
 da_2_182 dda_2_181 1e0
 da_2_182 dth_2_182 1.382309853962949e-6
 da_2_182 dda_2_182 -1e0
 t_2_182 COST 1e0
 t_2_182 absp_2_182 -1e0
 t_2_182 absm_2_182 -1e0
 th_2_183 dth_2_182 1e0
 th_2_183 dth_2_183 -1e0
 th_2_183 absp_2_183 1e0
 th_2_183 absm_2_183 -1e0
 da_2_183 dda_2_182 1e0
 da_2_183 dth_2_183 1.382309853962949e-6
 da_2_183 dda_2_183 -1e0
 t_2_183 COST 1e0
 t_2_183 absp_2_183 -1e0
 t_2_183 absm_2_183 -1e0
 th_2_184 dth_2_183 1e0
 th_2_184 dth_2_184 -1e0
 th_2_184 absp_2_184 1e0
 th_2_184 absm_2_184 -1e0
 da_2_184 dda_2_183 1e0
 da_2_184 dth_2_184 1.382309853962949e-6
 da_2_184 dda_2_184 -1e0
 t_2_184 COST 1e0
 t_2_184 absp_2_184 -1e0
 t_2_184 absm_2_184 -1e0
 th_2_185 dth_2_184 1e0
 th_2_185 dth_2_185 -1e0
 th_2_185 absp_2_185 1e0
 th_2_185 absm_2_185 -1e0
 da_2_185 dda_2_184 1e0
 da_2_185 dth_2_185 1.382309853962949e-6
 da_2_185 dda_2_185 -1e0
 t_2_185 COST 1e0
 t_2_185 absp_2_185 -1e0
 t_2_185 absm_2_185 -1e0
 th_2_186 dth_2_185 1e0
 th_2_186 dth_2_186 -1e0
 th_2_186 absp_2_186 1e0
 th_2_186 absm_2_186 -1e0
 da_2_186 dda_2_185 1e0
 da_2_186 dth_2_186 1.382309853962949e-6
 da_2_186 dda_2_186 -1e0
 t_2_186 COST 1e0
 t_2_186 absp_2_186 -1e0
 t_2_186 absm_2_186 -1e0
 th_2_187 dth_2_186 1e0
 th_2_187 dth_2_187 -1e0
 th_2_187 absp_2_187 1e0
 th_2_187 absm_2_187 -1e0
 da_2_187 dda_2_186 1e0
 da_2_187 dth_2_187 1.382309853962949e-6
 da_2_187 dda_2_187 -1e0
 t_2_187 COST 1e0
 t_2_187 absp_2_187 -1e0
 t_2_187 absm_2_187 -1e0
 th_2_188 dth_2_187 1e0
 th_2_188 dth_2_188 -1e0
 th_2_188 absp_2_188 1e0
 th_2_188 absm_2_188 -1e0
 da_2_188 dda_2_187 1e0
 da_2_188 dth_2_188 1.382309853962949e-6
 da_2_188 dda_2_188 -1e0
 t_2_188 COST 1e0
 t_2_188 absp_2_188 -1e0
 t_2_188 absm_2_188 -1e0
 th_2_189 dth_2_188 1e0
 th_2_189 dth_2_189 -1e0
 th_2_189 absp_2_189 1e0
 th_2_189 absm_2_189 -1e0
 da_2_189 dda_2_188 1e0
 da_2_189 dth_2_189 1.382309853962949e-6
 da_2_189 dda_2_189 -1e0
 t_2_189 COST 1e0
 t_2_189 absp_2_189 -1e0
 t_2_189 absm_2_189 -1e0
 th_2_190 dth_2_189 1e0
 th_2_190 dth_2_190 -1e0
 th_2_190 absp_2_190 1e0
 th_2_190 absm_2_190 -1e0
 da_2_190 dda_2_189 1e0
 da_2_190 dth_2_190 1.382309853962949e-6
 da_2_190 dda_2_190 -1e0
 t_2_190 COST 1e0
 t_2_190 absp_2_190 -1e0
 t_2_190 absm_2_190 -1e0
 th_2_191 dth_2_190 1e0
 th_2_191 dth_2_191 -1e0
 th_2_191 absp_2_191 1e0
 th_2_191 absm_2_191 -1e0
 da_2_191 dda_2_190 1e0
 da_2_191 dth_2_191 1.382309853962949e-6
 da_2_191 dda_2_191 -1e0
 t_2_191 COST 1e0
 t_2_191 absp_2_191 -1e0
 t_2_191 absm_2_191 -1e0
 th_2_192 dth_2_191 1e0
 th_2_192 dth_2_192 -1e0
 th_2_192 absp_2_192 1e0
 th_2_192 absm_2_192 -1e0
 da_2_192 dda_2_191 1e0
 da_2_192 dth_2_192 1.382309853962949e-6
 da_2_192 dda_2_192 -1e0
 t_2_192 COST 1e0
 t_2_192 absp_2_192 -1e0
 t_2_192 absm_2_192 -1e0
 th_2_193 dth_2_192 1e0
 th_2_193 dth_2_193 -1e0
 th_2_193 absp_2_193 1e0
 th_2_193 absm_2_193 -1e0
 da_2_193 dda_2_192 1e0
 da_2_193 dth_2_193 1.382309853962949e-6
 da_2_193 dda_2_193 -1e0
 t_2_193 COST 1e0
 t_2_193 absp_2_193 -1e0
 t_2_193 absm_2_193 -1e0
 th_2_194 dth_2_193 1e0
 th_2_194 dth_2_194 -1e0
 th_2_194 absp_2_194 1e0
 th_2_194 absm_2_194 -1e0
 da_2_194 dda_2_193 1e0
 da_2_194 dth_2_194 1.382309853962949e-6
 da_2_194 dda_2_194 -1e0
 t_2_194 COST 1e0
 t_2_194 absp_2_194 -1e0
 t_2_194 absm_2_194 -1e0
 th_2_195 dth_2_194 1e0
 th_2_195 dth_2_195 -1e0
 th_2_195 absp_2_195 1e0
 th_2_195 absm_2_195 -1e0
 da_2_195 dda_2_194 1e0
 da_2_195 dth_2_195 1.382309853962949e-6
 da_2_195 dda_2_195 -1e0
 t_2_195 COST 1e0
 t_2_195 absp_2_195 -1e0
 t_2_195 absm_2_195 -1e0
 th_2_196 dth_2_195 1e0
 th_2_196 dth_2_196 -1e0
 th_2_196 absp_2_196 1e0
 th_2_196 absm_2_196 -1e0
 da_2_196 dda_2_195 1e0
 da_2_196 dth_2_196 1.382309853962949e-6
 da_2_196 dda_2_196 -1e0
 t_2_196 COST 1e0
 t_2_196 absp_2_196 -1e0
 t_2_196 absm_2_196 -1e0
 th_2_197 dth_2_196 1e0
 th_2_197 dth_2_197 -1e0
 th_2_197 absp_2_197 1e0
 th_2_197 absm_2_197 -1e0
 da_2_197 dda_2_196 1e0
 da_2_197 dth_2_197 1.382309853962949e-6
 da_2_197 dda_2_197 -1e0
 t_2_197 COST 1e0
 t_2_197 absp_2_197 -1e0
 t_2_197 absm_2_197 -1e0
 th_2_198 dth_2_197 1e0
 th_2_198 dth_2_198 -1e0
 th_2_198 absp_2_198 1e0
 th_2_198 absm_2_198 -1e0
 da_2_198 dda_2_197 1e0
 da_2_198 dth_2_198 1.382309853962949e-6
 da_2_198 dda_2_198 -1e0
 t_2_198 COST 1e0
 t_2_198 absp_2_198 -1e0
 t_2_198 absm_2_198 -1e0
 th_2_199 dth_2_198 1e0
 th_2_199 dth_2_199 -1e0
 th_2_199 absp_2_199 1e0
 th_2_199 absm_2_199 -1e0
 da_2_199 dda_2_198 1e0
 da_2_199 dth_2_199 1.382309853962949e-6
 da_2_199 dda_2_199 -1e0
 t_2_199 COST 1e0
 t_2_199 absp_2_199 -1e0
 t_2_199 absm_2_199 -1e0
 th_2_200 dth_2_199 1e0
 th_2_200 dth_2_200 -1e0
 th_2_200 absp_2_200 1e0
 th_2_200 absm_2_200 -1e0
 da_2_200 dda_2_199 1e0
 da_2_200 dth_2_200 1.382309853962949e-6
 da_2_200 dda_2_200 -1e0
 t_2_200 COST 1e0
 t_2_200 absp_2_200 -1e0
 t_2_200 absm_2_200 -1e0
 th_2_201 dth_2_200 1e0
 th_2_201 dth_2_201 -1e0
 th_2_201 absp_2_201 1e0
 th_2_201 absm_2_201 -1e0
 da_2_201 dda_2_200 1e0
 da_2_201 dth_2_201 1.382309853962949e-6
 da_2_201 dda_2_201 -1e0
 t_2_201 COST 1e0
 t_2_201 absp_2_201 -1e0
 t_2_201 absm_2_201 -1e0
 th_2_202 dth_2_201 1e0
 th_2_202 dth_2_202 -1e0
 th_2_202 absp_2_202 1e0
 th_2_202 absm_2_202 -1e0
 da_2_202 dda_2_201 1e0
 da_2_202 dth_2_202 1.382309853962949e-6
 da_2_202 dda_2_202 -1e0
 t_2_202 COST 1e0
 t_2_202 absp_2_202 -1e0
 t_2_202 absm_2_202 -1e0
 th_2_203 dth_2_202 1e0
 th_2_203 dth_2_203 -1e0
 th_2_203 absp_2_203 1e0
 th_2_203 absm_2_203 -1e0
 da_2_203 dda_2_202 1e0
 da_2_203 dth_2_203 1.382309853962949e-6
 da_2_203 dda_2_203 -1e0
 t_2_203 COST 1e0
 t_2_203 absp_2_203 -1e0
 t_2_203 absm_2_203 -1e0
 th_2_204 dth_2_203 1e0
 th_2_204 dth_2_204 -1e0
 th_2_204 absp_2_204 1e0
 th_2_204 absm_2_204 -1e0
 da_2_204 dda_2_203 1e0
 da_2_204 dth_2_204 1.382309853962949e-6
 da_2_204 dda_2_204 -1e0
 t_2_204 COST 1e0
 t_2_204 absp_2_204 -1e0
 t_2_204 absm_2_204 -1e0
 th_2_205 dth_2_204 1e0
 th_2_205 dth_2_205 -1e0
 th_2_205 absp_2_205 1e0
 th_2_205 absm_2_205 -1e0
 da_2_205 dda_2_204 1e0
 da_2_205 dth_2_205 1.382309853962949e-6
 da_2_205 dda_2_205 -1e0
 t_2_205 COST 1e0
 t_2_205 absp_2_205 -1e0
 t_2_205 absm_2_205 -1e0
 th_2_206 dth_2_205 1e0
 th_2_206 dth_2_206 -1e0
 th_2_206 absp_2_206 1e0
 th_2_206 absm_2_206 -1e0
 da_2_206 dda_2_205 1e0
 da_2_206 dth_2_206 1.382309853962949e-6
 da_2_206 dda_2_206 -1e0
 t_2_206 COST 1e0
 t_2_206 absp_2_206 -1e0
 t_2_206 absm_2_206 -1e0
 th_2_207 dth_2_206 1e0
 th_2_207 dth_2_207 -1e0
 th_2_207 absp_2_207 1e0
 th_2_207 absm_2_207 -1e0
 da_2_207 dda_2_206 1e0
 da_2_207 dth_2_207 1.382309853962949e-6
 da_2_207 dda_2_207 -1e0
 t_2_207 COST 1e0
 t_2_207 absp_2_207 -1e0
 t_2_207 absm_2_207 -1e0
 th_2_208 dth_2_207 1e0
 th_2_208 dth_2_208 -1e0
 th_2_208 absp_2_208 1e0
 th_2_208 absm_2_208 -1e0
 da_2_208 dda_2_207 1e0
 da_2_208 dth_2_208 1.382309853962949e-6
 da_2_208 dda_2_208 -1e0
 t_2_208 COST 1e0
 t_2_208 absp_2_208 -1e0
 t_2_208 absm_2_208 -1e0
 th_2_209 dth_2_208 1e0
 th_2_209 dth_2_209 -1e0
 th_2_209 absp_2_209 1e0
 th_2_209 absm_2_209 -1e0
 da_2_209 dda_2_208 1e0
 da_2_209 dth_2_209 1.382309853962949e-6
 da_2_209 dda_2_209 -1e0
 t_2_209 COST 1e0
 t_2_209 absp_2_209 -1e0
 t_2_209 absm_2_209 -1e0
 th_2_210 dth_2_209 1e0
 th_2_210 dth_2_210 -1e0
 th_2_210 absp_2_210 1e0
 th_2_210 absm_2_210 -1e0
 da_2_210 dda_2_209 1e0
 da_2_210 dth_2_210 1.382309853962949e-6
 da_2_210 dda_2_210 -1e0
 t_2_210 COST 1e0
 t_2_210 absp_2_210 -1e0
 t_2_210 absm_2_210 -1e0
 th_2_211 dth_2_210 1e0
 th_2_211 dth_2_211 -1e0
 th_2_211 absp_2_211 1e0
 th_2_211 absm_2_211 -1e0
 da_2_211 dda_2_210 1e0
 da_2_211 dth_2_211 1.382309853962949e-6
 da_2_211 dda_2_211 -1e0
 t_2_211 COST 1e0
 t_2_211 absp_2_211 -1e0
 t_2_211 absm_2_211 -1e0
 th_2_212 dth_2_211 1e0
 th_2_212 dth_2_212 -1e0
 th_2_212 absp_2_212 1e0
 th_2_212 absm_2_212 -1e0
 da_2_212 dda_2_211 1e0
 da_2_212 dth_2_212 1.382309853962949e-6
 da_2_212 dda_2_212 -1e0
 t_2_212 COST 1e0
 t_2_212 absp_2_212 -1e0
 t_2_212 absm_2_212 -1e0
 th_2_213 dth_2_212 1e0
 th_2_213 dth_2_213 -1e0
 th_2_213 absp_2_213 1e0
 th_2_213 absm_2_213 -1e0
 da_2_213 dda_2_212 1e0
 da_2_213 dth_2_213 1.382309853962949e-6
 da_2_213 dda_2_213 -1e0
 t_2_213 COST 1e0
 t_2_213 absp_2_213 -1e0
 t_2_213 absm_2_213 -1e0
 th_2_214 dth_2_213 1e0
 th_2_214 dth_2_214 -1e0
 th_2_214 absp_2_214 1e0
 th_2_214 absm_2_214 -1e0
 da_2_214 dda_2_213 1e0
 da_2_214 dth_2_214 1.382309853962949e-6
 da_2_214 dda_2_214 -1e0
 t_2_214 COST 1e0
 t_2_214 absp_2_214 -1e0
 t_2_214 absm_2_214 -1e0
 th_2_215 dth_2_214 1e0
 th_2_215 dth_2_215 -1e0
 th_2_215 absp_2_215 1e0
 th_2_215 absm_2_215 -1e0
 da_2_215 dda_2_214 1e0
 da_2_215 dth_2_215 1.382309853962949e-6
 da_2_215 dda_2_215 -1e0
 t_2_215 COST 1e0
 t_2_215 absp_2_215 -1e0
 t_2_215 absm_2_215 -1e0
 th_2_216 dth_2_215 1e0
 th_2_216 dth_2_216 -1e0
 th_2_216 absp_2_216 1e0
 th_2_216 absm_2_216 -1e0
 da_2_216 dda_2_215 1e0
 da_2_216 dth_2_216 1.382309853962949e-6
 da_2_216 dda_2_216 -1e0
 t_2_216 COST 1e0
 t_2_216 absp_2_216 -1e0
 t_2_216 absm_2_216 -1e0
 th_2_217 dth_2_216 1e0
 th_2_217 dth_2_217 -1e0
 th_2_217 absp_2_217 1e0
 th_2_217 absm_2_217 -1e0
 da_2_217 dda_2_216 1e0
 da_2_217 dth_2_217 1.382309853962949e-6
 da_2_217 dda_2_217 -1e0
 t_2_217 COST 1e0
 t_2_217 absp_2_217 -1e0
 t_2_217 absm_2_217 -1e0
 th_2_218 dth_2_217 1e0
 th_2_218 dth_2_218 -1e0
 th_2_218 absp_2_218 1e0
 th_2_218 absm_2_218 -1e0
 da_2_218 dda_2_217 1e0
 da_2_218 dth_2_218 1.382309853962949e-6
 da_2_218 dda_2_218 -1e0
 t_2_218 COST 1e0
 t_2_218 absp_2_218 -1e0
 t_2_218 absm_2_218 -1e0
 th_2_219 dth_2_218 1e0
 th_2_219 dth_2_219 -1e0
 th_2_219 absp_2_219 1e0
 th_2_219 absm_2_219 -1e0
 da_2_219 dda_2_218 1e0
 da_2_219 dth_2_219 1.382309853962949e-6
 da_2_219 dda_2_219 -1e0
 t_2_219 COST 1e0
 t_2_219 absp_2_219 -1e0
 t_2_219 absm_2_219 -1e0
 th_2_220 dth_2_219 1e0
 th_2_220 dth_2_220 -1e0
 th_2_220 absp_2_220 1e0
 th_2_220 absm_2_220 -1e0
 da_2_220 dda_2_219 1e0
 da_2_220 dth_2_220 1.382309853962949e-6
 da_2_220 dda_2_220 -1e0
 t_2_220 COST 1e0
 t_2_220 absp_2_220 -1e0
 t_2_220 absm_2_220 -1e0
 th_2_221 dth_2_220 1e0
 th_2_221 dth_2_221 -1e0
 th_2_221 absp_2_221 1e0
 th_2_221 absm_2_221 -1e0
 da_2_221 dda_2_220 1e0
 da_2_221 dth_2_221 1.382309853962949e-6
 da_2_221 dda_2_221 -1e0
 t_2_221 COST 1e0
 t_2_221 absp_2_221 -1e0
 t_2_221 absm_2_221 -1e0
 th_2_222 dth_2_221 1e0
 th_2_222 dth_2_222 -1e0
 th_2_222 absp_2_222 1e0
 th_2_222 absm_2_222 -1e0
 da_2_222 dda_2_221 1e0
 da_2_222 dth_2_222 1.382309853962949e-6
 da_2_222 dda_2_222 -1e0
 t_2_222 COST 1e0
 t_2_222 absp_2_222 -1e0
 t_2_222 absm_2_222 -1e0
 th_2_223 dth_2_222 1e0
 th_2_223 dth_2_223 -1e0
 th_2_223 absp_2_223 1e0
 th_2_223 absm_2_223 -1e0
 da_2_223 dda_2_222 1e0
 da_2_223 dth_2_223 1.382309853962949e-6
 da_2_223 dda_2_223 -1e0
 t_2_223 COST 1e0
 t_2_223 absp_2_223 -1e0
 t_2_223 absm_2_223 -1e0
 th_2_224 dth_2_223 1e0
 th_2_224 dth_2_224 -1e0
 th_2_224 absp_2_224 1e0
 th_2_224 absm_2_224 -1e0
 da_2_224 dda_2_223 1e0
 da_2_224 dth_2_224 1.382309853962949e-6
 da_2_224 dda_2_224 -1e0
 t_2_224 COST 1e0
 t_2_224 absp_2_224 -1e0
 t_2_224 absm_2_224 -1e0
 th_2_225 dth_2_224 1e0
 th_2_225 dth_2_225 -1e0
 th_2_225 absp_2_225 1e0
 th_2_225 absm_2_225 -1e0
 da_2_225 dda_2_224 1e0
 da_2_225 dth_2_225 1.382309853962949e-6
 da_2_225 dda_2_225 -1e0
 t_2_225 COST 1e0
 t_2_225 absp_2_225 -1e0
 t_2_225 absm_2_225 -1e0
 th_2_226 dth_2_225 1e0
 th_2_226 dth_2_226 -1e0
 th_2_226 absp_2_226 1e0
 th_2_226 absm_2_226 -1e0
 da_2_226 dda_2_225 1e0
 da_2_226 dth_2_226 1.382309853962949e-6
 da_2_226 dda_2_226 -1e0
 t_2_226 COST 1e0
 t_2_226 absp_2_226 -1e0
 t_2_226 absm_2_226 -1e0
 th_2_227 dth_2_226 1e0
 th_2_227 dth_2_227 -1e0
 th_2_227 absp_2_227 1e0
 th_2_227 absm_2_227 -1e0
 da_2_227 dda_2_226 1e0
 da_2_227 dth_2_227 1.382309853962949e-6
 da_2_227 dda_2_227 -1e0
 t_2_227 COST 1e0
 t_2_227 absp_2_227 -1e0
 t_2_227 absm_2_227 -1e0
 th_2_228 dth_2_227 1e0
 th_2_228 dth_2_228 -1e0
 th_2_228 absp_2_228 1e0
 th_2_228 absm_2_228 -1e0
 da_2_228 dda_2_227 1e0
 da_2_228 dth_2_228 1.382309853962949e-6
 da_2_228 dda_2_228 -1e0
 t_2_228 COST 1e0
 t_2_228 absp_2_228 -1e0
 t_2_228 absm_2_228 -1e0
 th_2_229 dth_2_228 1e0
 th_2_229 dth_2_229 -1e0
 th_2_229 absp_2_229 1e0
 th_2_229 absm_2_229 -1e0
 da_2_229 dda_2_228 1e0
 da_2_229 dth_2_229 1.382309853962949e-6
 da_2_229 dda_2_229 -1e0
 t_2_229 COST 1e0
 t_2_229 absp_2_229 -1e0
 t_2_229 absm_2_229 -1e0
 th_2_230 dth_2_229 1e0
 th_2_230 dth_2_230 -1e0
 th_2_230 absp_2_230 1e0
 th_2_230 absm_2_230 -1e0
 da_2_230 dda_2_229 1e0
 da_2_230 dth_2_230 1.382309853962949e-6
 da_2_230 dda_2_230 -1e0
 t_2_230 COST 1e0
 t_2_230 absp_2_230 -1e0
 t_2_230 absm_2_230 -1e0
 th_2_231 dth_2_230 1e0
 th_2_231 dth_2_231 -1e0
 th_2_231 absp_2_231 1e0
 th_2_231 absm_2_231 -1e0
 da_2_231 dda_2_230 1e0
 da_2_231 dth_2_231 1.382309853962949e-6
 da_2_231 dda_2_231 -1e0
 t_2_231 COST 1e0
 t_2_231 absp_2_231 -1e0
 t_2_231 absm_2_231 -1e0
 th_2_232 dth_2_231 1e0
 th_2_232 dth_2_232 -1e0
 th_2_232 absp_2_232 1e0
 th_2_232 absm_2_232 -1e0
 da_2_232 dda_2_231 1e0
 da_2_232 dth_2_232 1.382309853962949e-6
 da_2_232 dda_2_232 -1e0
 t_2_232 COST 1e0
 t_2_232 absp_2_232 -1e0
 t_2_232 absm_2_232 -1e0
 th_2_233 dth_2_232 1e0
 th_2_233 dth_2_233 -1e0
 th_2_233 absp_2_233 1e0
 th_2_233 absm_2_233 -1e0
 da_2_233 dda_2_232 1e0
 da_2_233 dth_2_233 1.382309853962949e-6
 da_2_233 dda_2_233 -1e0
 t_2_233 COST 1e0
 t_2_233 absp_2_233 -1e0
 t_2_233 absm_2_233 -1e0
 th_2_234 dth_2_233 1e0
 th_2_234 dth_2_234 -1e0
 th_2_234 absp_2_234 1e0
 th_2_234 absm_2_234 -1e0
 da_2_234 dda_2_233 1e0
 da_2_234 dth_2_234 1.382309853962949e-6
 da_2_234 dda_2_234 -1e0
 t_2_234 COST 1e0
 t_2_234 absp_2_234 -1e0
 t_2_234 absm_2_234 -1e0
 th_2_235 dth_2_234 1e0
 th_2_235 dth_2_235 -1e0
 th_2_235 absp_2_235 1e0
 th_2_235 absm_2_235 -1e0
 da_2_235 dda_2_234 1e0
 da_2_235 dth_2_235 1.382309853962949e-6
 da_2_235 dda_2_235 -1e0
 t_2_235 COST 1e0
 t_2_235 absp_2_235 -1e0
 t_2_235 absm_2_235 -1e0
 th_2_236 dth_2_235 1e0
 th_2_236 dth_2_236 -1e0
 th_2_236 absp_2_236 1e0
 th_2_236 absm_2_236 -1e0
 da_2_236 dda_2_235 1e0
 da_2_236 dth_2_236 1.382309853962949e-6
 da_2_236 dda_2_236 -1e0
 t_2_236 COST 1e0
 t_2_236 absp_2_236 -1e0
 t_2_236 absm_2_236 -1e0
 th_2_237 dth_2_236 1e0
 th_2_237 dth_2_237 -1e0
 th_2_237 absp_2_237 1e0
 th_2_237 absm_2_237 -1e0
 da_2_237 dda_2_236 1e0
 da_2_237 dth_2_237 1.382309853962949e-6
 da_2_237 dda_2_237 -1e0
 t_2_237 COST 1e0
 t_2_237 absp_2_237 -1e0
 t_2_237 absm_2_237 -1e0
 th_2_238 dth_2_237 1e0
 th_2_238 dth_2_238 -1e0
 th_2_238 absp_2_238 1e0
 th_2_238 absm_2_238 -1e0
 da_2_238 dda_2_237 1e0
 da_2_238 dth_2_238 1.382309853962949e-6
 da_2_238 dda_2_238 -1e0
 t_2_238 COST 1e0
 t_2_238 absp_2_238 -1e0
 t_2_238 absm_2_238 -1e0
 th_2_239 dth_2_238 1e0
 th_2_239 dth_2_239 -1e0
 th_2_239 absp_2_239 1e0
 th_2_239 absm_2_239 -1e0
 da_2_239 dda_2_238 1e0
 da_2_239 dth_2_239 1.382309853962949e-6
 da_2_239 dda_2_239 -1e0
 t_2_239 COST 1e0
 t_2_239 absp_2_239 -1e0
 t_2_239 absm_2_239 -1e0
 th_2_240 dth_2_239 1e0
 th_2_240 dth_2_240 -1e0
 th_2_240 absp_2_240 1e0
 th_2_240 absm_2_240 -1e0
 da_2_240 dda_2_239 1e0
 da_2_240 dth_2_240 1.382309853962949e-6
 da_2_240 dda_2_240 -1e0
 t_2_240 COST 1e0
 t_2_240 absp_2_240 -1e0
 t_2_240 absm_2_240 -1e0
 th_2_241 dth_2_240 1e0
 th_2_241 dth_2_241 -1e0
 th_2_241 absp_2_241 1e0
 th_2_241 absm_2_241 -1e0
 da_2_241 dda_2_240 1e0
 da_2_241 dth_2_241 1.382309853962949e-6
 da_2_241 dda_2_241 -1e0
 t_2_241 COST 1e0
 t_2_241 absp_2_241 -1e0
 t_2_241 absm_2_241 -1e0
 th_2_242 dth_2_241 1e0
 th_2_242 dth_2_242 -1e0
 th_2_242 absp_2_242 1e0
 th_2_242 absm_2_242 -1e0
 da_2_242 dda_2_241 1e0
 da_2_242 dth_2_242 1.382309853962949e-6
 da_2_242 dda_2_242 -1e0
 t_2_242 COST 1e0
 t_2_242 absp_2_242 -1e0
 t_2_242 absm_2_242 -1e0
 th_2_243 dth_2_242 1e0
 th_2_243 dth_2_243 -1e0
 th_2_243 absp_2_243 1e0
 th_2_243 absm_2_243 -1e0
 da_2_243 dda_2_242 1e0
 da_2_243 dth_2_243 1.382309853962949e-6
 da_2_243 dda_2_243 -1e0
 t_2_243 COST 1e0
 t_2_243 absp_2_243 -1e0
 t_2_243 absm_2_243 -1e0
 th_2_244 dth_2_243 1e0
 th_2_244 dth_2_244 -1e0
 th_2_244 absp_2_244 1e0
 th_2_244 absm_2_244 -1e0
 da_2_244 dda_2_243 1e0
 da_2_244 dth_2_244 1.382309853962949e-6
 da_2_244 dda_2_244 -1e0
 t_2_244 COST 1e0
 t_2_244 absp_2_244 -1e0
 t_2_244 absm_2_244 -1e0
 th_2_245 dth_2_244 1e0
 th_2_245 dth_2_245 -1e0
 th_2_245 absp_2_245 1e0
 th_2_245 absm_2_245 -1e0
 da_2_245 dda_2_244 1e0
 da_2_245 dth_2_245 1.382309853962949e-6
 da_2_245 dda_2_245 -1e0
 t_2_245 COST 1e0
 t_2_245 absp_2_245 -1e0
 t_2_245 absm_2_245 -1e0
 th_2_246 dth_2_245 1e0
 th_2_246 dth_2_246 -1e0
 th_2_246 absp_2_246 1e0
 th_2_246 absm_2_246 -1e0
 da_2_246 dda_2_245 1e0
 da_2_246 dth_2_246 1.382309853962949e-6
 da_2_246 dda_2_246 -1e0
 t_2_246 COST 1e0
 t_2_246 absp_2_246 -1e0
 t_2_246 absm_2_246 -1e0
 th_2_247 dth_2_246 1e0
 th_2_247 dth_2_247 -1e0
 th_2_247 absp_2_247 1e0
 th_2_247 absm_2_247 -1e0
 da_2_247 dda_2_246 1e0
 da_2_247 dth_2_247 1.382309853962949e-6
 da_2_247 dda_2_247 -1e0
 t_2_247 COST 1e0
 t_2_247 absp_2_247 -1e0
 t_2_247 absm_2_247 -1e0
 th_2_248 dth_2_247 1e0
 th_2_248 dth_2_248 -1e0
 th_2_248 absp_2_248 1e0
 th_2_248 absm_2_248 -1e0
 da_2_248 dda_2_247 1e0
 da_2_248 dth_2_248 1.382309853962949e-6
 da_2_248 dda_2_248 -1e0
 t_2_248 COST 1e0
 t_2_248 absp_2_248 -1e0
 t_2_248 absm_2_248 -1e0
 th_2_249 dth_2_248 1e0
 th_2_249 dth_2_249 -1e0
 th_2_249 absp_2_249 1e0
 th_2_249 absm_2_249 -1e0
 da_2_249 dda_2_248 1e0
 da_2_249 dth_2_249 1.382309853962949e-6
 da_2_249 dda_2_249 -1e0
 t_2_249 COST 1e0
 t_2_249 absp_2_249 -1e0
 t_2_249 absm_2_249 -1e0
 th_2_250 dth_2_249 1e0
 th_2_250 dth_2_250 -1e0
 th_2_250 absp_2_250 1e0
 th_2_250 absm_2_250 -1e0
 da_2_250 dda_2_249 1e0
 da_2_250 dth_2_250 1.382309853962949e-6
 da_2_250 dda_2_250 -1e0
 t_2_250 COST 1e0
 t_2_250 absp_2_250 -1e0
 t_2_250 absm_2_250 -1e0
 th_2_251 dth_2_250 1e0
 th_2_251 dth_2_251 -1e0
 th_2_251 absp_2_251 1e0
 th_2_251 absm_2_251 -1e0
 da_2_251 dda_2_250 1e0
 da_2_251 dth_2_251 1.382309853962949e-6
 da_2_251 dda_2_251 -1e0
 t_2_251 COST 1e0
 t_2_251 absp_2_251 -1e0
 t_2_251 absm_2_251 -1e0
 th_2_252 dth_2_251 1e0
 th_2_252 dth_2_252 -1e0
 th_2_252 absp_2_252 1e0
 th_2_252 absm_2_252 -1e0
 da_2_252 dda_2_251 1e0
 da_2_252 dth_2_252 1.382309853962949e-6
 da_2_252 dda_2_252 -1e0
 t_2_252 COST 1e0
 t_2_252 absp_2_252 -1e0
 t_2_252 absm_2_252 -1e0
 th_2_253 dth_2_252 1e0
 th_2_253 dth_2_253 -1e0
 th_2_253 absp_2_253 1e0
 th_2_253 absm_2_253 -1e0
 da_2_253 dda_2_252 1e0
 da_2_253 dth_2_253 1.382309853962949e-6
 da_2_253 dda_2_253 -1e0
 t_2_253 COST 1e0
 t_2_253 absp_2_253 -1e0
 t_2_253 absm_2_253 -1e0
 th_2_254 dth_2_253 1e0
 th_2_254 dth_2_254 -1e0
 th_2_254 absp_2_254 1e0
 th_2_254 absm_2_254 -1e0
 da_2_254 dda_2_253 1e0
 da_2_254 dth_2_254 1.382309853962949e-6
 da_2_254 dda_2_254 -1e0
 t_2_254 COST 1e0
 t_2_254 absp_2_254 -1e0
 t_2_254 absm_2_254 -1e0
 th_2_255 dth_2_254 1e0
 th_2_255 dth_2_255 -1e0
 th_2_255 absp_2_255 1e0
 th_2_255 absm_2_255 -1e0
 da_2_255 dda_2_254 1e0
 da_2_255 dth_2_255 1.382309853962949e-6
 da_2_255 dda_2_255 -1e0
 t_2_255 COST 1e0
 t_2_255 absp_2_255 -1e0
 t_2_255 absm_2_255 -1e0
 th_2_256 dth_2_255 1e0
 th_2_256 dth_2_256 -1e0
 th_2_256 absp_2_256 1e0
 th_2_256 absm_2_256 -1e0
 da_2_256 dda_2_255 1e0
 da_2_256 dth_2_256 1.382309853962949e-6
 da_2_256 dda_2_256 -1e0
 t_2_256 COST 1e0
 t_2_256 absp_2_256 -1e0
 t_2_256 absm_2_256 -1e0
 th_2_257 dth_2_256 1e0
 th_2_257 dth_2_257 -1e0
 th_2_257 absp_2_257 1e0
 th_2_257 absm_2_257 -1e0
 da_2_257 dda_2_256 1e0
 da_2_257 dth_2_257 1.382309853962949e-6
 da_2_257 dda_2_257 -1e0
 t_2_257 COST 1e0
 t_2_257 absp_2_257 -1e0
 t_2_257 absm_2_257 -1e0
 th_2_258 dth_2_257 1e0
 th_2_258 dth_2_258 -1e0
 th_2_258 absp_2_258 1e0
 th_2_258 absm_2_258 -1e0
 da_2_258 dda_2_257 1e0
 da_2_258 dth_2_258 1.382309853962949e-6
 da_2_258 dda_2_258 -1e0
 t_2_258 COST 1e0
 t_2_258 absp_2_258 -1e0
 t_2_258 absm_2_258 -1e0
 th_2_259 dth_2_258 1e0
 th_2_259 dth_2_259 -1e0
 th_2_259 absp_2_259 1e0
 th_2_259 absm_2_259 -1e0
 da_2_259 dda_2_258 1e0
 da_2_259 dth_2_259 1.382309853962949e-6
 da_2_259 dda_2_259 -1e0
 t_2_259 COST 1e0
 t_2_259 absp_2_259 -1e0
 t_2_259 absm_2_259 -1e0
 th_2_260 dth_2_259 1e0
 th_2_260 dth_2_260 -1e0
 th_2_260 absp_2_260 1e0
 th_2_260 absm_2_260 -1e0
 da_2_260 dda_2_259 1e0
 da_2_260 dth_2_260 1.382309853962949e-6
 da_2_260 dda_2_260 -1e0
 t_2_260 COST 1e0
 t_2_260 absp_2_260 -1e0
 t_2_260 absm_2_260 -1e0
 th_2_261 dth_2_260 1e0
 th_2_261 dth_2_261 -1e0
 th_2_261 absp_2_261 1e0
 th_2_261 absm_2_261 -1e0
 da_2_261 dda_2_260 1e0
 da_2_261 dth_2_261 1.382309853962949e-6
 da_2_261 dda_2_261 -1e0
 t_2_261 COST 1e0
 t_2_261 absp_2_261 -1e0
 t_2_261 absm_2_261 -1e0
 th_2_262 dth_2_261 1e0
 th_2_262 dth_2_262 -1e0
 th_2_262 absp_2_262 1e0
 th_2_262 absm_2_262 -1e0
 da_2_262 dda_2_261 1e0
 da_2_262 dth_2_262 1.382309853962949e-6
 da_2_262 dda_2_262 -1e0
 t_2_262 COST 1e0
 t_2_262 absp_2_262 -1e0
 t_2_262 absm_2_262 -1e0
 th_2_263 dth_2_262 1e0
 th_2_263 dth_2_263 -1e0
 th_2_263 absp_2_263 1e0
 th_2_263 absm_2_263 -1e0
 da_2_263 dda_2_262 1e0
 da_2_263 dth_2_263 1.382309853962949e-6
 da_2_263 dda_2_263 -1e0
 t_2_263 COST 1e0
 t_2_263 absp_2_263 -1e0
 t_2_263 absm_2_263 -1e0
 th_2_264 dth_2_263 1e0
 th_2_264 dth_2_264 -1e0
 th_2_264 absp_2_264 1e0
 th_2_264 absm_2_264 -1e0
 da_2_264 dda_2_263 1e0
 da_2_264 dth_2_264 1.382309853962949e-6
 da_2_264 dda_2_264 -1e0
 t_2_264 COST 1e0
 t_2_264 absp_2_264 -1e0
 t_2_264 absm_2_264 -1e0
 th_2_265 dth_2_264 1e0
 th_2_265 dth_2_265 -1e0
 th_2_265 absp_2_265 1e0
 th_2_265 absm_2_265 -1e0
 da_2_265 dda_2_264 1e0
 da_2_265 dth_2_265 1.382309853962949e-6
 da_2_265 dda_2_265 -1e0
 t_2_265 COST 1e0
 t_2_265 absp_2_265 -1e0
 t_2_265 absm_2_265 -1e0
 th_2_266 dth_2_265 1e0
 th_2_266 dth_2_266 -1e0
 th_2_266 absp_2_266 1e0
 th_2_266 absm_2_266 -1e0
 da_2_266 dda_2_265 1e0
 da_2_266 dth_2_266 1.382309853962949e-6
 da_2_266 dda_2_266 -1e0
 t_2_266 COST 1e0
 t_2_266 absp_2_266 -1e0
 t_2_266 absm_2_266 -1e0
 th_2_267 dth_2_266 1e0
 th_2_267 dth_2_267 -1e0
 th_2_267 absp_2_267 1e0
 th_2_267 absm_2_267 -1e0
 da_2_267 dda_2_266 1e0
 da_2_267 dth_2_267 1.382309853962949e-6
 da_2_267 dda_2_267 -1e0
 t_2_267 COST 1e0
 t_2_267 absp_2_267 -1e0
 t_2_267 absm_2_267 -1e0
 th_2_268 dth_2_267 1e0
 th_2_268 dth_2_268 -1e0
 th_2_268 absp_2_268 1e0
 th_2_268 absm_2_268 -1e0
 da_2_268 dda_2_267 1e0
 da_2_268 dth_2_268 1.382309853962949e-6
 da_2_268 dda_2_268 -1e0
 t_2_268 COST 1e0
 t_2_268 absp_2_268 -1e0
 t_2_268 absm_2_268 -1e0
 th_2_269 dth_2_268 1e0
 th_2_269 dth_2_269 -1e0
 th_2_269 absp_2_269 1e0
 th_2_269 absm_2_269 -1e0
 da_2_269 dda_2_268 1e0
 da_2_269 dth_2_269 1.382309853962949e-6
 da_2_269 dda_2_269 -1e0
 t_2_269 COST 1e0
 t_2_269 absp_2_269 -1e0
 t_2_269 absm_2_269 -1e0
 th_2_270 dth_2_269 1e0
 th_2_270 dth_2_270 -1e0
 th_2_270 absp_2_270 1e0
 th_2_270 absm_2_270 -1e0
 da_2_270 dda_2_269 1e0
 da_2_270 dth_2_270 1.382309853962949e-6
 da_2_270 dda_2_270 -1e0
 t_2_270 COST 1e0
 t_2_270 absp_2_270 -1e0
 t_2_270 absm_2_270 -1e0
 th_2_271 dth_2_270 1e0
 th_2_271 dth_2_271 -1e0
 th_2_271 absp_2_271 1e0
 th_2_271 absm_2_271 -1e0
 da_2_271 dda_2_270 1e0
 da_2_271 dth_2_271 1.382309853962949e-6
 da_2_271 dda_2_271 -1e0
 t_2_271 COST 1e0
 t_2_271 absp_2_271 -1e0
 t_2_271 absm_2_271 -1e0
 th_2_272 dth_2_271 1e0
 th_2_272 dth_2_272 -1e0
 th_2_272 absp_2_272 1e0
 th_2_272 absm_2_272 -1e0
 da_2_272 dda_2_271 1e0
 da_2_272 dth_2_272 1.382309853962949e-6
 da_2_272 dda_2_272 -1e0
 t_2_272 COST 1e0
 t_2_272 absp_2_272 -1e0
 t_2_272 absm_2_272 -1e0
 th_2_273 dth_2_272 1e0
 th_2_273 dth_2_273 -1e0
 th_2_273 absp_2_273 1e0
 th_2_273 absm_2_273 -1e0
 da_2_273 dda_2_272 1e0
 da_2_273 dth_2_273 1.382309853962949e-6
 da_2_273 dda_2_273 -1e0
 t_2_273 COST 1e0
 t_2_273 absp_2_273 -1e0
 t_2_273 absm_2_273 -1e0
 th_2_274 dth_2_273 1e0
 th_2_274 dth_2_274 -1e0
 th_2_274 absp_2_274 1e0
 th_2_274 absm_2_274 -1e0
 da_2_274 dda_2_273 1e0
 da_2_274 dth_2_274 1.382309853962949e-6
 da_2_274 dda_2_274 -1e0
 t_2_274 COST 1e0
 t_2_274 absp_2_274 -1e0
 t_2_274 absm_2_274 -1e0
 th_2_275 dth_2_274 1e0
 th_2_275 dth_2_275 -1e0
 th_2_275 absp_2_275 1e0
 th_2_275 absm_2_275 -1e0
 da_2_275 dda_2_274 1e0
 da_2_275 dth_2_275 1.382309853962949e-6
 da_2_275 dda_2_275 -1e0
 t_2_275 COST 1e0
 t_2_275 absp_2_275 -1e0
 t_2_275 absm_2_275 -1e0
 th_2_276 dth_2_275 1e0
 th_2_276 dth_2_276 -1e0
 th_2_276 absp_2_276 1e0
 th_2_276 absm_2_276 -1e0
 da_2_276 dda_2_275 1e0
 da_2_276 dth_2_276 1.382309853962949e-6
 da_2_276 dda_2_276 -1e0
 t_2_276 COST 1e0
 t_2_276 absp_2_276 -1e0
 t_2_276 absm_2_276 -1e0
 th_2_277 dth_2_276 1e0
 th_2_277 dth_2_277 -1e0
 th_2_277 absp_2_277 1e0
 th_2_277 absm_2_277 -1e0
 da_2_277 dda_2_276 1e0
 da_2_277 dth_2_277 1.382309853962949e-6
 da_2_277 dda_2_277 -1e0
 t_2_277 COST 1e0
 t_2_277 absp_2_277 -1e0
 t_2_277 absm_2_277 -1e0
 th_2_278 dth_2_277 1e0
 th_2_278 dth_2_278 -1e0
 th_2_278 absp_2_278 1e0
 th_2_278 absm_2_278 -1e0
 da_2_278 dda_2_277 1e0
 da_2_278 dth_2_278 1.382309853962949e-6
 da_2_278 dda_2_278 -1e0
 t_2_278 COST 1e0
 t_2_278 absp_2_278 -1e0
 t_2_278 absm_2_278 -1e0
 th_2_279 dth_2_278 1e0
 th_2_279 dth_2_279 -1e0
 th_2_279 absp_2_279 1e0
 th_2_279 absm_2_279 -1e0
 da_2_279 dda_2_278 1e0
 da_2_279 dth_2_279 1.382309853962949e-6
 da_2_279 dda_2_279 -1e0
 t_2_279 COST 1e0
 t_2_279 absp_2_279 -1e0
 t_2_279 absm_2_279 -1e0
 th_2_280 dth_2_279 1e0
 th_2_280 dth_2_280 -1e0
 th_2_280 absp_2_280 1e0
 th_2_280 absm_2_280 -1e0
 da_2_280 dda_2_279 1e0
 da_2_280 dth_2_280 1.382309853962949e-6
 da_2_280 dda_2_280 -1e0
 t_2_280 COST 1e0
 t_2_280 absp_2_280 -1e0
 t_2_280 absm_2_280 -1e0
 th_2_281 dth_2_280 1e0
 th_2_281 dth_2_281 -1e0
 th_2_281 absp_2_281 1e0
 th_2_281 absm_2_281 -1e0
 da_2_281 dda_2_280 1e0
 da_2_281 dth_2_281 1.382309853962949e-6
 da_2_281 dda_2_281 -1e0
 t_2_281 COST 1e0
 t_2_281 absp_2_281 -1e0
 t_2_281 absm_2_281 -1e0
 th_2_282 dth_2_281 1e0
 th_2_282 dth_2_282 -1e0
 th_2_282 absp_2_282 1e0
 th_2_282 absm_2_282 -1e0
 da_2_282 dda_2_281 1e0
 da_2_282 dth_2_282 1.382309853962949e-6
 da_2_282 dda_2_282 -1e0
 t_2_282 COST 1e0
 t_2_282 absp_2_282 -1e0
 t_2_282 absm_2_282 -1e0
 th_2_283 dth_2_282 1e0
 th_2_283 dth_2_283 -1e0
 th_2_283 absp_2_283 1e0
 th_2_283 absm_2_283 -1e0
 da_2_283 dda_2_282 1e0
 da_2_283 dth_2_283 1.382309853962949e-6
 da_2_283 dda_2_283 -1e0
 t_2_283 COST 1e0
 t_2_283 absp_2_283 -1e0
 t_2_283 absm_2_283 -1e0
 th_2_284 dth_2_283 1e0
 th_2_284 dth_2_284 -1e0
 th_2_284 absp_2_284 1e0
 th_2_284 absm_2_284 -1e0
 da_2_284 dda_2_283 1e0
 da_2_284 dth_2_284 1.382309853962949e-6
 da_2_284 dda_2_284 -1e0
 t_2_284 COST 1e0
 t_2_284 absp_2_284 -1e0
 t_2_284 absm_2_284 -1e0
 th_2_285 dth_2_284 1e0
 th_2_285 dth_2_285 -1e0
 th_2_285 absp_2_285 1e0
 th_2_285 absm_2_285 -1e0
 da_2_285 dda_2_284 1e0
 da_2_285 dth_2_285 1.382309853962949e-6
 da_2_285 dda_2_285 -1e0
 t_2_285 COST 1e0
 t_2_285 absp_2_285 -1e0
 t_2_285 absm_2_285 -1e0
 th_2_286 dth_2_285 1e0
 th_2_286 dth_2_286 -1e0
 th_2_286 absp_2_286 1e0
 th_2_286 absm_2_286 -1e0
 da_2_286 dda_2_285 1e0
 da_2_286 dth_2_286 1.382309853962949e-6
 da_2_286 dda_2_286 -1e0
 t_2_286 COST 1e0
 t_2_286 absp_2_286 -1e0
 t_2_286 absm_2_286 -1e0
 th_2_287 dth_2_286 1e0
 th_2_287 dth_2_287 -1e0
 th_2_287 absp_2_287 1e0
 th_2_287 absm_2_287 -1e0
 da_2_287 dda_2_286 1e0
 da_2_287 dth_2_287 1.382309853962949e-6
 da_2_287 dda_2_287 -1e0
 t_2_287 COST 1e0
 t_2_287 absp_2_287 -1e0
 t_2_287 absm_2_287 -1e0
 th_2_288 dth_2_287 1e0
 th_2_288 dth_2_288 -1e0
 th_2_288 absp_2_288 1e0
 th_2_288 absm_2_288 -1e0
 da_2_288 dda_2_287 1e0
 da_2_288 dth_2_288 1.382309853962949e-6
 da_2_288 dda_2_288 -1e0
 t_2_288 COST 1e0
 t_2_288 absp_2_288 -1e0
 t_2_288 absm_2_288 -1e0
 th_2_289 dth_2_288 1e0
 th_2_289 dth_2_289 -1e0
 th_2_289 absp_2_289 1e0
 th_2_289 absm_2_289 -1e0
 da_2_289 dda_2_288 1e0
 da_2_289 dth_2_289 1.382309853962949e-6
 da_2_289 dda_2_289 -1e0
 t_2_289 COST 1e0
 t_2_289 absp_2_289 -1e0
 t_2_289 absm_2_289 -1e0
 th_2_290 dth_2_289 1e0
 th_2_290 dth_2_290 -1e0
 th_2_290 absp_2_290 1e0
 th_2_290 absm_2_290 -1e0
 da_2_290 dda_2_289 1e0
 da_2_290 dth_2_290 1.382309853962949e-6
 da_2_290 dda_2_290 -1e0
 t_2_290 COST 1e0
 t_2_290 absp_2_290 -1e0
 t_2_290 absm_2_290 -1e0
 th_2_291 dth_2_290 1e0
 th_2_291 dth_2_291 -1e0
 th_2_291 absp_2_291 1e0
 th_2_291 absm_2_291 -1e0
 da_2_291 dda_2_290 1e0
 da_2_291 dth_2_291 1.382309853962949e-6
 da_2_291 dda_2_291 -1e0
 t_2_291 COST 1e0
 t_2_291 absp_2_291 -1e0
 t_2_291 absm_2_291 -1e0
 th_2_292 dth_2_291 1e0
 th_2_292 dth_2_292 -1e0
 th_2_292 absp_2_292 1e0
 th_2_292 absm_2_292 -1e0
 da_2_292 dda_2_291 1e0
 da_2_292 dth_2_292 1.382309853962949e-6
 da_2_292 dda_2_292 -1e0
 t_2_292 COST 1e0
 t_2_292 absp_2_292 -1e0
 t_2_292 absm_2_292 -1e0
 th_2_293 dth_2_292 1e0
 th_2_293 dth_2_293 -1e0
 th_2_293 absp_2_293 1e0
 th_2_293 absm_2_293 -1e0
 da_2_293 dda_2_292 1e0
 da_2_293 dth_2_293 1.382309853962949e-6
 da_2_293 dda_2_293 -1e0
 t_2_293 COST 1e0
 t_2_293 absp_2_293 -1e0
 t_2_293 absm_2_293 -1e0
 th_2_294 dth_2_293 1e0
 th_2_294 dth_2_294 -1e0
 th_2_294 absp_2_294 1e0
 th_2_294 absm_2_294 -1e0
 da_2_294 dda_2_293 1e0
 da_2_294 dth_2_294 1.382309853962949e-6
 da_2_294 dda_2_294 -1e0
 t_2_294 COST 1e0
 t_2_294 absp_2_294 -1e0
 t_2_294 absm_2_294 -1e0
 th_2_295 dth_2_294 1e0
 th_2_295 dth_2_295 -1e0
 th_2_295 absp_2_295 1e0
 th_2_295 absm_2_295 -1e0
 da_2_295 dda_2_294 1e0
 da_2_295 dth_2_295 1.382309853962949e-6
 da_2_295 dda_2_295 -1e0
 t_2_295 COST 1e0
 t_2_295 absp_2_295 -1e0
 t_2_295 absm_2_295 -1e0
 th_2_296 dth_2_295 1e0
 th_2_296 dth_2_296 -1e0
 th_2_296 absp_2_296 1e0
 th_2_296 absm_2_296 -1e0
 da_2_296 dda_2_295 1e0
 da_2_296 dth_2_296 1.382309853962949e-6
 da_2_296 dda_2_296 -1e0
 t_2_296 COST 1e0
 t_2_296 absp_2_296 -1e0
 t_2_296 absm_2_296 -1e0
 th_2_297 dth_2_296 1e0
 th_2_297 dth_2_297 -1e0
 th_2_297 absp_2_297 1e0
 th_2_297 absm_2_297 -1e0
 da_2_297 dda_2_296 1e0
 da_2_297 dth_2_297 1.382309853962949e-6
 da_2_297 dda_2_297 -1e0
 t_2_297 COST 1e0
 t_2_297 absp_2_297 -1e0
 t_2_297 absm_2_297 -1e0
 th_2_298 dth_2_297 1e0
 th_2_298 dth_2_298 -1e0
 th_2_298 absp_2_298 1e0
 th_2_298 absm_2_298 -1e0
 da_2_298 dda_2_297 1e0
 da_2_298 dth_2_298 1.382309853962949e-6
 da_2_298 dda_2_298 -1e0
 t_2_298 COST 1e0
 t_2_298 absp_2_298 -1e0
 t_2_298 absm_2_298 -1e0
 th_2_299 dth_2_298 1e0
 th_2_299 dth_2_299 -1e0
 th_2_299 absp_2_299 1e0
 th_2_299 absm_2_299 -1e0
 da_2_299 dda_2_298 1e0
 da_2_299 dth_2_299 1.382309853962949e-6
 da_2_299 dda_2_299 -1e0
 t_2_299 COST 1e0
 t_2_299 absp_2_299 -1e0
 t_2_299 absm_2_299 -1e0
 th_2_300 dth_2_299 1e0
 th_2_300 dth_2_300 -1e0
 th_2_300 absp_2_300 1e0
 th_2_300 absm_2_300 -1e0
 da_2_300 dda_2_299 1e0
 da_2_300 dth_2_300 1.382309853962949e-6
 da_2_300 dda_2_300 -1e0
 t_2_300 COST 1e0
 t_2_300 absp_2_300 -1e0
 t_2_300 absm_2_300 -1e0
 th_2_301 dth_2_300 1e0
 th_2_301 dth_2_301 -1e0
 th_2_301 absp_2_301 1e0
 th_2_301 absm_2_301 -1e0
 da_2_301 dda_2_300 1e0
 da_2_301 dth_2_301 1.382309853962949e-6
 da_2_301 dda_2_301 -1e0
 t_2_301 COST 1e0
 t_2_301 absp_2_301 -1e0
 t_2_301 absm_2_301 -1e0
 th_2_302 dth_2_301 1e0
 th_2_302 dth_2_302 -1e0
 th_2_302 absp_2_302 1e0
 th_2_302 absm_2_302 -1e0
 da_2_302 dda_2_301 1e0
 da_2_302 dth_2_302 1.382309853962949e-6
 da_2_302 dda_2_302 -1e0
 t_2_302 COST 1e0
 t_2_302 absp_2_302 -1e0
 t_2_302 absm_2_302 -1e0
 th_2_303 dth_2_302 1e0
 th_2_303 dth_2_303 -1e0
 th_2_303 absp_2_303 1e0
 th_2_303 absm_2_303 -1e0
 da_2_303 dda_2_302 1e0
 da_2_303 dth_2_303 1.382309853962949e-6
 da_2_303 dda_2_303 -1e0
 t_2_303 COST 1e0
 t_2_303 absp_2_303 -1e0
 t_2_303 absm_2_303 -1e0
 th_2_304 dth_2_303 1e0
 th_2_304 dth_2_304 -1e0
 th_2_304 absp_2_304 1e0
 th_2_304 absm_2_304 -1e0
 da_2_304 dda_2_303 1e0
 da_2_304 dth_2_304 1.382309853962949e-6
 da_2_304 dda_2_304 -1e0
 t_2_304 COST 1e0
 t_2_304 absp_2_304 -1e0
 t_2_304 absm_2_304 -1e0
 th_2_305 dth_2_304 1e0
 th_2_305 dth_2_305 -1e0
 th_2_305 absp_2_305 1e0
 th_2_305 absm_2_305 -1e0
 da_2_305 dda_2_304 1e0
 da_2_305 dth_2_305 1.382309853962949e-6
 da_2_305 dda_2_305 -1e0
 t_2_305 COST 1e0
 t_2_305 absp_2_305 -1e0
 t_2_305 absm_2_305 -1e0
 th_2_306 dth_2_305 1e0
 th_2_306 dth_2_306 -1e0
 th_2_306 absp_2_306 1e0
 th_2_306 absm_2_306 -1e0
 da_2_306 dda_2_305 1e0
 da_2_306 dth_2_306 1.382309853962949e-6
 da_2_306 dda_2_306 -1e0
 t_2_306 COST 1e0
 t_2_306 absp_2_306 -1e0
 t_2_306 absm_2_306 -1e0
 th_2_307 dth_2_306 1e0
 th_2_307 dth_2_307 -1e0
 th_2_307 absp_2_307 1e0
 th_2_307 absm_2_307 -1e0
 da_2_307 dda_2_306 1e0
 da_2_307 dth_2_307 1.382309853962949e-6
 da_2_307 dda_2_307 -1e0
 t_2_307 COST 1e0
 t_2_307 absp_2_307 -1e0
 t_2_307 absm_2_307 -1e0
 th_2_308 dth_2_307 1e0
 th_2_308 dth_2_308 -1e0
 th_2_308 absp_2_308 1e0
 th_2_308 absm_2_308 -1e0
 da_2_308 dda_2_307 1e0
 da_2_308 dth_2_308 1.382309853962949e-6
 da_2_308 dda_2_308 -1e0
 t_2_308 COST 1e0
 t_2_308 absp_2_308 -1e0
 t_2_308 absm_2_308 -1e0
 th_2_309 dth_2_308 1e0
 th_2_309 dth_2_309 -1e0
 th_2_309 absp_2_309 1e0
 th_2_309 absm_2_309 -1e0
 da_2_309 dda_2_308 1e0
 da_2_309 dth_2_309 1.382309853962949e-6
 da_2_309 dda_2_309 -1e0
 t_2_309 COST 1e0
 t_2_309 absp_2_309 -1e0
 t_2_309 absm_2_309 -1e0
 th_2_310 dth_2_309 1e0
 th_2_310 dth_2_310 -1e0
 th_2_310 absp_2_310 1e0
 th_2_310 absm_2_310 -1e0
 da_2_310 dda_2_309 1e0
 da_2_310 dth_2_310 1.382309853962949e-6
 da_2_310 dda_2_310 -1e0
 t_2_310 COST 1e0
 t_2_310 absp_2_310 -1e0
 t_2_310 absm_2_310 -1e0
 th_2_311 dth_2_310 1e0
 th_2_311 dth_2_311 -1e0
 th_2_311 absp_2_311 1e0
 th_2_311 absm_2_311 -1e0
 da_2_311 dda_2_310 1e0
 da_2_311 dth_2_311 1.382309853962949e-6
 da_2_311 dda_2_311 -1e0
 t_2_311 COST 1e0
 t_2_311 absp_2_311 -1e0
 t_2_311 absm_2_311 -1e0
 th_2_312 dth_2_311 1e0
 th_2_312 dth_2_312 -1e0
 th_2_312 absp_2_312 1e0
 th_2_312 absm_2_312 -1e0
 da_2_312 dda_2_311 1e0
 da_2_312 dth_2_312 1.382309853962949e-6
 da_2_312 dda_2_312 -1e0
 t_2_312 COST 1e0
 t_2_312 absp_2_312 -1e0
 t_2_312 absm_2_312 -1e0
 th_2_313 dth_2_312 1e0
 th_2_313 dth_2_313 -1e0
 th_2_313 absp_2_313 1e0
 th_2_313 absm_2_313 -1e0
 da_2_313 dda_2_312 1e0
 da_2_313 dth_2_313 1.382309853962949e-6
 da_2_313 dda_2_313 -1e0
 t_2_313 COST 1e0
 t_2_313 absp_2_313 -1e0
 t_2_313 absm_2_313 -1e0
 th_2_314 dth_2_313 1e0
 th_2_314 dth_2_314 -1e0
 th_2_314 absp_2_314 1e0
 th_2_314 absm_2_314 -1e0
 da_2_314 dda_2_313 1e0
 da_2_314 dth_2_314 1.382309853962949e-6
 da_2_314 dda_2_314 -1e0
 t_2_314 COST 1e0
 t_2_314 absp_2_314 -1e0
 t_2_314 absm_2_314 -1e0
 th_2_315 dth_2_314 1e0
 th_2_315 dth_2_315 -1e0
 th_2_315 absp_2_315 1e0
 th_2_315 absm_2_315 -1e0
 da_2_315 dda_2_314 1e0
 da_2_315 dth_2_315 1.382309853962949e-6
 da_2_315 dda_2_315 -1e0
 t_2_315 COST 1e0
 t_2_315 absp_2_315 -1e0
 t_2_315 absm_2_315 -1e0
 th_2_316 dth_2_315 1e0
 th_2_316 dth_2_316 -1e0
 th_2_316 absp_2_316 1e0
 th_2_316 absm_2_316 -1e0
 da_2_316 dda_2_315 1e0
 da_2_316 dth_2_316 1.382309853962949e-6
 da_2_316 dda_2_316 -1e0
 t_2_316 COST 1e0
 t_2_316 absp_2_316 -1e0
 t_2_316 absm_2_316 -1e0
 th_2_317 dth_2_316 1e0
 th_2_317 dth_2_317 -1e0
 th_2_317 absp_2_317 1e0
 th_2_317 absm_2_317 -1e0
 da_2_317 dda_2_316 1e0
 da_2_317 dth_2_317 1.382309853962949e-6
 da_2_317 dda_2_317 -1e0
 t_2_317 COST 1e0
 t_2_317 absp_2_317 -1e0
 t_2_317 absm_2_317 -1e0
 th_2_318 dth_2_317 1e0
 th_2_318 dth_2_318 -1e0
 th_2_318 absp_2_318 1e0
 th_2_318 absm_2_318 -1e0
 da_2_318 dda_2_317 1e0
 da_2_318 dth_2_318 1.382309853962949e-6
 da_2_318 dda_2_318 -1e0
 t_2_318 COST 1e0
 t_2_318 absp_2_318 -1e0
 t_2_318 absm_2_318 -1e0
 th_2_319 dth_2_318 1e0
 th_2_319 dth_2_319 -1e0
 th_2_319 absp_2_319 1e0
 th_2_319 absm_2_319 -1e0
 da_2_319 dda_2_318 1e0
 da_2_319 dth_2_319 1.382309853962949e-6
 da_2_319 dda_2_319 -1e0
 t_2_319 COST 1e0
 t_2_319 absp_2_319 -1e0
 t_2_319 absm_2_319 -1e0
 th_2_320 dth_2_319 1e0
 th_2_320 dth_2_320 -1e0
 th_2_320 absp_2_320 1e0
 th_2_320 absm_2_320 -1e0
 da_2_320 dda_2_319 1e0
 da_2_320 dth_2_320 1.382309853962949e-6
 da_2_320 dda_2_320 -1e0
 t_2_320 COST 1e0
 t_2_320 absp_2_320 -1e0
 t_2_320 absm_2_320 -1e0
 th_2_321 dth_2_320 1e0
 th_2_321 dth_2_321 -1e0
 th_2_321 absp_2_321 1e0
 th_2_321 absm_2_321 -1e0
 da_2_321 dda_2_320 1e0
 da_2_321 dth_2_321 1.382309853962949e-6
 da_2_321 dda_2_321 -1e0
 t_2_321 COST 1e0
 t_2_321 absp_2_321 -1e0
 t_2_321 absm_2_321 -1e0
 th_2_322 dth_2_321 1e0
 th_2_322 dth_2_322 -1e0
 th_2_322 absp_2_322 1e0
 th_2_322 absm_2_322 -1e0
 da_2_322 dda_2_321 1e0
 da_2_322 dth_2_322 1.382309853962949e-6
 da_2_322 dda_2_322 -1e0
 t_2_322 COST 1e0
 t_2_322 absp_2_322 -1e0
 t_2_322 absm_2_322 -1e0
 th_2_323 dth_2_322 1e0
 th_2_323 dth_2_323 -1e0
 th_2_323 absp_2_323 1e0
 th_2_323 absm_2_323 -1e0
 da_2_323 dda_2_322 1e0
 da_2_323 dth_2_323 1.382309853962949e-6
 da_2_323 dda_2_323 -1e0
 t_2_323 COST 1e0
 t_2_323 absp_2_323 -1e0
 t_2_323 absm_2_323 -1e0
 th_2_324 dth_2_323 1e0
 th_2_324 dth_2_324 -1e0
 th_2_324 absp_2_324 1e0
 th_2_324 absm_2_324 -1e0
 da_2_324 dda_2_323 1e0
 da_2_324 dth_2_324 1.382309853962949e-6
 da_2_324 dda_2_324 -1e0
 t_2_324 COST 1e0
 t_2_324 absp_2_324 -1e0
 t_2_324 absm_2_324 -1e0
 th_2_325 dth_2_324 1e0
 th_2_325 dth_2_325 -1e0
 th_2_325 absp_2_325 1e0
 th_2_325 absm_2_325 -1e0
 da_2_325 dda_2_324 1e0
 da_2_325 dth_2_325 1.382309853962949e-6
 da_2_325 dda_2_325 -1e0
 t_2_325 COST 1e0
 t_2_325 absp_2_325 -1e0
 t_2_325 absm_2_325 -1e0
 th_2_326 dth_2_325 1e0
 th_2_326 dth_2_326 -1e0
 th_2_326 absp_2_326 1e0
 th_2_326 absm_2_326 -1e0
 da_2_326 dda_2_325 1e0
 da_2_326 dth_2_326 1.382309853962949e-6
 da_2_326 dda_2_326 -1e0
 t_2_326 COST 1e0
 t_2_326 absp_2_326 -1e0
 t_2_326 absm_2_326 -1e0
 th_2_327 dth_2_326 1e0
 th_2_327 dth_2_327 -1e0
 th_2_327 absp_2_327 1e0
 th_2_327 absm_2_327 -1e0
 da_2_327 dda_2_326 1e0
 da_2_327 dth_2_327 1.382309853962949e-6
 da_2_327 dda_2_327 -1e0
 t_2_327 COST 1e0
 t_2_327 absp_2_327 -1e0
 t_2_327 absm_2_327 -1e0
 th_2_328 dth_2_327 1e0
 th_2_328 dth_2_328 -1e0
 th_2_328 absp_2_328 1e0
 th_2_328 absm_2_328 -1e0
 da_2_328 dda_2_327 1e0
 da_2_328 dth_2_328 1.382309853962949e-6
 da_2_328 dda_2_328 -1e0
 t_2_328 COST 1e0
 t_2_328 absp_2_328 -1e0
 t_2_328 absm_2_328 -1e0
 th_2_329 dth_2_328 1e0
 th_2_329 dth_2_329 -1e0
 th_2_329 absp_2_329 1e0
 th_2_329 absm_2_329 -1e0
 da_2_329 dda_2_328 1e0
 da_2_329 dth_2_329 1.382309853962949e-6
 da_2_329 dda_2_329 -1e0
 t_2_329 COST 1e0
 t_2_329 absp_2_329 -1e0
 t_2_329 absm_2_329 -1e0
 th_2_330 dth_2_329 1e0
 th_2_330 dth_2_330 -1e0
 th_2_330 absp_2_330 1e0
 th_2_330 absm_2_330 -1e0
 da_2_330 dda_2_329 1e0
 da_2_330 dth_2_330 1.382309853962949e-6
 da_2_330 dda_2_330 -1e0
 t_2_330 COST 1e0
 t_2_330 absp_2_330 -1e0
 t_2_330 absm_2_330 -1e0
 th_2_331 dth_2_330 1e0
 th_2_331 dth_2_331 -1e0
 th_2_331 absp_2_331 1e0
 th_2_331 absm_2_331 -1e0
 da_2_331 dda_2_330 1e0
 da_2_331 dth_2_331 1.382309853962949e-6
 da_2_331 dda_2_331 -1e0
 t_2_331 COST 1e0
 t_2_331 absp_2_331 -1e0
 t_2_331 absm_2_331 -1e0
 th_2_332 dth_2_331 1e0
 th_2_332 dth_2_332 -1e0
 th_2_332 absp_2_332 1e0
 th_2_332 absm_2_332 -1e0
 da_2_332 dda_2_331 1e0
 da_2_332 dth_2_332 1.382309853962949e-6
 da_2_332 dda_2_332 -1e0
 t_2_332 COST 1e0
 t_2_332 absp_2_332 -1e0
 t_2_332 absm_2_332 -1e0
 th_2_333 dth_2_332 1e0
 th_2_333 dth_2_333 -1e0
 th_2_333 absp_2_333 1e0
 th_2_333 absm_2_333 -1e0
 da_2_333 dda_2_332 1e0
 da_2_333 dth_2_333 1.382309853962949e-6
 da_2_333 dda_2_333 -1e0
 t_2_333 COST 1e0
 t_2_333 absp_2_333 -1e0
 t_2_333 absm_2_333 -1e0
 th_2_334 dth_2_333 1e0
 th_2_334 dth_2_334 -1e0
 th_2_334 absp_2_334 1e0
 th_2_334 absm_2_334 -1e0
 da_2_334 dda_2_333 1e0
 da_2_334 dth_2_334 1.382309853962949e-6
 da_2_334 dda_2_334 -1e0
 t_2_334 COST 1e0
 t_2_334 absp_2_334 -1e0
 t_2_334 absm_2_334 -1e0
 th_2_335 dth_2_334 1e0
 th_2_335 dth_2_335 -1e0
 th_2_335 absp_2_335 1e0
 th_2_335 absm_2_335 -1e0
 da_2_335 dda_2_334 1e0
 da_2_335 dth_2_335 1.382309853962949e-6
 da_2_335 dda_2_335 -1e0
 t_2_335 COST 1e0
 t_2_335 absp_2_335 -1e0
 t_2_335 absm_2_335 -1e0
 th_2_336 dth_2_335 1e0
 th_2_336 dth_2_336 -1e0
 th_2_336 absp_2_336 1e0
 th_2_336 absm_2_336 -1e0
 da_2_336 dda_2_335 1e0
 da_2_336 dth_2_336 1.382309853962949e-6
 da_2_336 dda_2_336 -1e0
 t_2_336 COST 1e0
 t_2_336 absp_2_336 -1e0
 t_2_336 absm_2_336 -1e0
 th_2_337 dth_2_336 1e0
 th_2_337 dth_2_337 -1e0
 th_2_337 absp_2_337 1e0
 th_2_337 absm_2_337 -1e0
 da_2_337 dda_2_336 1e0
 da_2_337 dth_2_337 1.382309853962949e-6
 da_2_337 dda_2_337 -1e0
 t_2_337 COST 1e0
 t_2_337 absp_2_337 -1e0
 t_2_337 absm_2_337 -1e0
 th_2_338 dth_2_337 1e0
 th_2_338 dth_2_338 -1e0
 th_2_338 absp_2_338 1e0
 th_2_338 absm_2_338 -1e0
 da_2_338 dda_2_337 1e0
 da_2_338 dth_2_338 1.382309853962949e-6
 da_2_338 dda_2_338 -1e0
 t_2_338 COST 1e0
 t_2_338 absp_2_338 -1e0
 t_2_338 absm_2_338 -1e0
 th_2_339 dth_2_338 1e0
 th_2_339 dth_2_339 -1e0
 th_2_339 absp_2_339 1e0
 th_2_339 absm_2_339 -1e0
 da_2_339 dda_2_338 1e0
 da_2_339 dth_2_339 1.382309853962949e-6
 da_2_339 dda_2_339 -1e0
 t_2_339 COST 1e0
 t_2_339 absp_2_339 -1e0
 t_2_339 absm_2_339 -1e0
 th_2_340 dth_2_339 1e0
 th_2_340 dth_2_340 -1e0
 th_2_340 absp_2_340 1e0
 th_2_340 absm_2_340 -1e0
 da_2_340 dda_2_339 1e0
 da_2_340 dth_2_340 1.382309853962949e-6
 da_2_340 dda_2_340 -1e0
 t_2_340 COST 1e0
 t_2_340 absp_2_340 -1e0
 t_2_340 absm_2_340 -1e0
 th_2_341 dth_2_340 1e0
 th_2_341 dth_2_341 -1e0
 th_2_341 absp_2_341 1e0
 th_2_341 absm_2_341 -1e0
 da_2_341 dda_2_340 1e0
 da_2_341 dth_2_341 1.382309853962949e-6
 da_2_341 dda_2_341 -1e0
 t_2_341 COST 1e0
 t_2_341 absp_2_341 -1e0
 t_2_341 absm_2_341 -1e0
 th_2_342 dth_2_341 1e0
 th_2_342 dth_2_342 -1e0
 th_2_342 absp_2_342 1e0
 th_2_342 absm_2_342 -1e0
 da_2_342 dda_2_341 1e0
 da_2_342 dth_2_342 1.382309853962949e-6
 da_2_342 dda_2_342 -1e0
 t_2_342 COST 1e0
 t_2_342 absp_2_342 -1e0
 t_2_342 absm_2_342 -1e0
 th_2_343 dth_2_342 1e0
 th_2_343 dth_2_343 -1e0
 th_2_343 absp_2_343 1e0
 th_2_343 absm_2_343 -1e0
 da_2_343 dda_2_342 1e0
 da_2_343 dth_2_343 1.382309853962949e-6
 da_2_343 dda_2_343 -1e0
 t_2_343 COST 1e0
 t_2_343 absp_2_343 -1e0
 t_2_343 absm_2_343 -1e0
 th_2_344 dth_2_343 1e0
 th_2_344 dth_2_344 -1e0
 th_2_344 absp_2_344 1e0
 th_2_344 absm_2_344 -1e0
 da_2_344 dda_2_343 1e0
 da_2_344 dth_2_344 1.382309853962949e-6
 da_2_344 dda_2_344 -1e0
 t_2_344 COST 1e0
 t_2_344 absp_2_344 -1e0
 t_2_344 absm_2_344 -1e0
 th_2_345 dth_2_344 1e0
 th_2_345 dth_2_345 -1e0
 th_2_345 absp_2_345 1e0
 th_2_345 absm_2_345 -1e0
 da_2_345 dda_2_344 1e0
 da_2_345 dth_2_345 1.382309853962949e-6
 da_2_345 dda_2_345 -1e0
 t_2_345 COST 1e0
 t_2_345 absp_2_345 -1e0
 t_2_345 absm_2_345 -1e0
 th_2_346 dth_2_345 1e0
 th_2_346 dth_2_346 -1e0
 th_2_346 absp_2_346 1e0
 th_2_346 absm_2_346 -1e0
 da_2_346 dda_2_345 1e0
 da_2_346 dth_2_346 1.382309853962949e-6
 da_2_346 dda_2_346 -1e0
 t_2_346 COST 1e0
 t_2_346 absp_2_346 -1e0
 t_2_346 absm_2_346 -1e0
 th_2_347 dth_2_346 1e0
 th_2_347 dth_2_347 -1e0
 th_2_347 absp_2_347 1e0
 th_2_347 absm_2_347 -1e0
 da_2_347 dda_2_346 1e0
 da_2_347 dth_2_347 1.382309853962949e-6
 da_2_347 dda_2_347 -1e0
 t_2_347 COST 1e0
 t_2_347 absp_2_347 -1e0
 t_2_347 absm_2_347 -1e0
 th_2_348 dth_2_347 1e0
 th_2_348 dth_2_348 -1e0
 th_2_348 absp_2_348 1e0
 th_2_348 absm_2_348 -1e0
 da_2_348 dda_2_347 1e0
 da_2_348 dth_2_348 1.382309853962949e-6
 da_2_348 dda_2_348 -1e0
 t_2_348 COST 1e0
 t_2_348 absp_2_348 -1e0
 t_2_348 absm_2_348 -1e0
 th_2_349 dth_2_348 1e0
 th_2_349 dth_2_349 -1e0
 th_2_349 absp_2_349 1e0
 th_2_349 absm_2_349 -1e0
 da_2_349 dda_2_348 1e0
 da_2_349 dth_2_349 1.382309853962949e-6
 da_2_349 dda_2_349 -1e0
 t_2_349 COST 1e0
 t_2_349 absp_2_349 -1e0
 t_2_349 absm_2_349 -1e0
 th_2_350 dth_2_349 1e0
 th_2_350 dth_2_350 -1e0
 th_2_350 absp_2_350 1e0
 th_2_350 absm_2_350 -1e0
 da_2_350 dda_2_349 1e0
 da_2_350 dth_2_350 1.382309853962949e-6
 da_2_350 dda_2_350 -1e0
 t_2_350 COST 1e0
 t_2_350 absp_2_350 -1e0
 t_2_350 absm_2_350 -1e0
 th_2_351 dth_2_350 1e0
 th_2_351 dth_2_351 -1e0
 th_2_351 absp_2_351 1e0
 th_2_351 absm_2_351 -1e0
 da_2_351 dda_2_350 1e0
 da_2_351 dth_2_351 1.382309853962949e-6
 da_2_351 dda_2_351 -1e0
 t_2_351 COST 1e0
 t_2_351 absp_2_351 -1e0
 t_2_351 absm_2_351 -1e0
 th_2_352 dth_2_351 1e0
 th_2_352 dth_2_352 -1e0
 th_2_352 absp_2_352 1e0
 th_2_352 absm_2_352 -1e0
 da_2_352 dda_2_351 1e0
 da_2_352 dth_2_352 1.382309853962949e-6
 da_2_352 dda_2_352 -1e0
 t_2_352 COST 1e0
 t_2_352 absp_2_352 -1e0
 t_2_352 absm_2_352 -1e0
 th_2_353 dth_2_352 1e0
 th_2_353 dth_2_353 -1e0
 th_2_353 absp_2_353 1e0
 th_2_353 absm_2_353 -1e0
 da_2_353 dda_2_352 1e0
 da_2_353 dth_2_353 1.382309853962949e-6
 da_2_353 dda_2_353 -1e0
 t_2_353 COST 1e0
 t_2_353 absp_2_353 -1e0
 t_2_353 absm_2_353 -1e0
 th_2_354 dth_2_353 1e0
 th_2_354 dth_2_354 -1e0
 th_2_354 absp_2_354 1e0
 th_2_354 absm_2_354 -1e0
 da_2_354 dda_2_353 1e0
 da_2_354 dth_2_354 1.382309853962949e-6
 da_2_354 dda_2_354 -1e0
 t_2_354 COST 1e0
 t_2_354 absp_2_354 -1e0
 t_2_354 absm_2_354 -1e0
 th_2_355 dth_2_354 1e0
 th_2_355 dth_2_355 -1e0
 th_2_355 absp_2_355 1e0
 th_2_355 absm_2_355 -1e0
 da_2_355 dda_2_354 1e0
 da_2_355 dth_2_355 1.382309853962949e-6
 da_2_355 dda_2_355 -1e0
 t_2_355 COST 1e0
 t_2_355 absp_2_355 -1e0
 t_2_355 absm_2_355 -1e0
 th_2_356 dth_2_355 1e0
 th_2_356 dth_2_356 -1e0
 th_2_356 absp_2_356 1e0
 th_2_356 absm_2_356 -1e0
 da_2_356 dda_2_355 1e0
 da_2_356 dth_2_356 1.382309853962949e-6
 da_2_356 dda_2_356 -1e0
 t_2_356 COST 1e0
 t_2_356 absp_2_356 -1e0
 t_2_356 absm_2_356 -1e0
 th_2_357 dth_2_356 1e0
 th_2_357 dth_2_357 -1e0
 th_2_357 absp_2_357 1e0
 th_2_357 absm_2_357 -1e0
 da_2_357 dda_2_356 1e0
 da_2_357 dth_2_357 1.382309853962949e-6
 da_2_357 dda_2_357 -1e0
 t_2_357 COST 1e0
 t_2_357 absp_2_357 -1e0
 t_2_357 absm_2_357 -1e0
 th_2_358 dth_2_357 1e0
 th_2_358 dth_2_358 -1e0
 th_2_358 absp_2_358 1e0
 th_2_358 absm_2_358 -1e0
 da_2_358 dda_2_357 1e0
 da_2_358 dth_2_358 1.382309853962949e-6
 da_2_358 dda_2_358 -1e0
 t_2_358 COST 1e0
 t_2_358 absp_2_358 -1e0
 t_2_358 absm_2_358 -1e0
 th_2_359 dth_2_358 1e0
 th_2_359 dth_2_359 -1e0
 th_2_359 absp_2_359 1e0
 th_2_359 absm_2_359 -1e0
 da_2_359 dda_2_358 1e0
 da_2_359 dth_2_359 1.382309853962949e-6
 da_2_359 dda_2_359 -1e0
 t_2_359 COST 1e0
 t_2_359 absp_2_359 -1e0
 t_2_359 absm_2_359 -1e0
 th_2_360 dth_2_359 1e0
 th_2_360 dth_2_360 -1e0
 th_2_360 absp_2_360 1e0
 th_2_360 absm_2_360 -1e0
 da_2_360 dda_2_359 1e0
 da_2_360 dth_2_360 1.382309853962949e-6
 da_2_360 dda_2_360 -1e0
 t_2_360 COST 1e0
 t_2_360 absp_2_360 -1e0
 t_2_360 absm_2_360 -1e0
 th_2_361 dth_2_360 1e0
 th_2_361 dth_2_361 -1e0
 th_2_361 absp_2_361 1e0
 th_2_361 absm_2_361 -1e0
 da_2_361 dda_2_360 1e0
 da_2_361 dth_2_361 1.382309853962949e-6
 da_2_361 dda_2_361 -1e0
 t_2_361 COST 1e0
 t_2_361 absp_2_361 -1e0
 t_2_361 absm_2_361 -1e0
 th_2_362 dth_2_361 1e0
 th_2_362 dth_2_362 -1e0
 th_2_362 absp_2_362 1e0
 th_2_362 absm_2_362 -1e0
 da_2_362 dda_2_361 1e0
 da_2_362 dth_2_362 1.382309853962949e-6
 da_2_362 dda_2_362 -1e0
 t_2_362 COST 1e0
 t_2_362 absp_2_362 -1e0
 t_2_362 absm_2_362 -1e0
 th_2_363 dth_2_362 1e0
 th_2_363 dth_2_363 -1e0
 th_2_363 absp_2_363 1e0
 th_2_363 absm_2_363 -1e0
 da_2_363 dda_2_362 1e0
 da_2_363 dth_2_363 1.382309853962949e-6
 da_2_363 dda_2_363 -1e0
 t_2_363 COST 1e0
 t_2_363 absp_2_363 -1e0
 t_2_363 absm_2_363 -1e0
 th_2_364 dth_2_363 1e0
 th_2_364 dth_2_364 -1e0
 th_2_364 absp_2_364 1e0
 th_2_364 absm_2_364 -1e0
 da_2_364 dda_2_363 1e0
 da_2_364 dth_2_364 1.382309853962949e-6
 da_2_364 dda_2_364 -1e0
 t_2_364 COST 1e0
 t_2_364 absp_2_364 -1e0
 t_2_364 absm_2_364 -1e0
 th_2_365 dth_2_364 1e0
 th_2_365 dth_2_365 -1e0
 th_2_365 absp_2_365 1e0
 th_2_365 absm_2_365 -1e0
 da_2_365 dda_2_364 1e0
 da_2_365 dth_2_365 1.382309853962949e-6
 da_2_365 dda_2_365 -1e0
 t_2_365 COST 1e0
 t_2_365 absp_2_365 -1e0
 t_2_365 absm_2_365 -1e0
 th_2_366 dth_2_365 1e0
 th_2_366 dth_2_366 -1e0
 th_2_366 absp_2_366 1e0
 th_2_366 absm_2_366 -1e0
 da_2_366 dda_2_365 1e0
 da_2_366 dth_2_366 1.382309853962949e-6
 da_2_366 dda_2_366 -1e0
 t_2_366 COST 1e0
 t_2_366 absp_2_366 -1e0
 t_2_366 absm_2_366 -1e0
 th_2_367 dth_2_366 1e0
 th_2_367 dth_2_367 -1e0
 th_2_367 absp_2_367 1e0
 th_2_367 absm_2_367 -1e0
 da_2_367 dda_2_366 1e0
 da_2_367 dth_2_367 1.382309853962949e-6
 da_2_367 dda_2_367 -1e0
 t_2_367 COST 1e0
 t_2_367 absp_2_367 -1e0
 t_2_367 absm_2_367 -1e0
 th_2_368 dth_2_367 1e0
 th_2_368 dth_2_368 -1e0
 th_2_368 absp_2_368 1e0
 th_2_368 absm_2_368 -1e0
 da_2_368 dda_2_367 1e0
 da_2_368 dth_2_368 1.382309853962949e-6
 da_2_368 dda_2_368 -1e0
 t_2_368 COST 1e0
 t_2_368 absp_2_368 -1e0
 t_2_368 absm_2_368 -1e0
 th_2_369 dth_2_368 1e0
 th_2_369 dth_2_369 -1e0
 th_2_369 absp_2_369 1e0
 th_2_369 absm_2_369 -1e0
 da_2_369 dda_2_368 1e0
 da_2_369 dth_2_369 1.382309853962949e-6
 da_2_369 dda_2_369 -1e0
 t_2_369 COST 1e0
 t_2_369 absp_2_369 -1e0
 t_2_369 absm_2_369 -1e0
 th_2_370 dth_2_369 1e0
 th_2_370 dth_2_370 -1e0
 th_2_370 absp_2_370 1e0
 th_2_370 absm_2_370 -1e0
 da_2_370 dda_2_369 1e0
 da_2_370 dth_2_370 1.382309853962949e-6
 da_2_370 dda_2_370 -1e0
 t_2_370 COST 1e0
 t_2_370 absp_2_370 -1e0
 t_2_370 absm_2_370 -1e0
 th_2_371 dth_2_370 1e0
 th_2_371 dth_2_371 -1e0
 th_2_371 absp_2_371 1e0
 th_2_371 absm_2_371 -1e0
 da_2_371 dda_2_370 1e0
 da_2_371 dth_2_371 1.382309853962949e-6
 da_2_371 dda_2_371 -1e0
 t_2_371 COST 1e0
 t_2_371 absp_2_371 -1e0
 t_2_371 absm_2_371 -1e0
 th_2_372 dth_2_371 1e0
 th_2_372 dth_2_372 -1e0
 th_2_372 absp_2_372 1e0
 th_2_372 absm_2_372 -1e0
 da_2_372 dda_2_371 1e0
 da_2_372 dth_2_372 1.382309853962949e-6
 da_2_372 dda_2_372 -1e0
 t_2_372 COST 1e0
 t_2_372 absp_2_372 -1e0
 t_2_372 absm_2_372 -1e0
 th_2_373 dth_2_372 1e0
 th_2_373 dth_2_373 -1e0
 th_2_373 absp_2_373 1e0
 th_2_373 absm_2_373 -1e0
 da_2_373 dda_2_372 1e0
 da_2_373 dth_2_373 1.382309853962949e-6
 da_2_373 dda_2_373 -1e0
 t_2_373 COST 1e0
 t_2_373 absp_2_373 -1e0
 t_2_373 absm_2_373 -1e0
 th_2_374 dth_2_373 1e0
 th_2_374 dth_2_374 -1e0
 th_2_374 absp_2_374 1e0
 th_2_374 absm_2_374 -1e0
 da_2_374 dda_2_373 1e0
 da_2_374 dth_2_374 1.382309853962949e-6
 da_2_374 dda_2_374 -1e0
 t_2_374 COST 1e0
 t_2_374 absp_2_374 -1e0
 t_2_374 absm_2_374 -1e0
 th_2_375 dth_2_374 1e0
 th_2_375 dth_2_375 -1e0
 th_2_375 absp_2_375 1e0
 th_2_375 absm_2_375 -1e0
 da_2_375 dda_2_374 1e0
 da_2_375 dth_2_375 1.382309853962949e-6
 da_2_375 dda_2_375 -1e0
 t_2_375 COST 1e0
 t_2_375 absp_2_375 -1e0
 t_2_375 absm_2_375 -1e0
 th_2_376 dth_2_375 1e0
 th_2_376 dth_2_376 -1e0
 th_2_376 absp_2_376 1e0
 th_2_376 absm_2_376 -1e0
 da_2_376 dda_2_375 1e0
 da_2_376 dth_2_376 1.382309853962949e-6
 da_2_376 dda_2_376 -1e0
 t_2_376 COST 1e0
 t_2_376 absp_2_376 -1e0
 t_2_376 absm_2_376 -1e0
 th_2_377 dth_2_376 1e0
 th_2_377 dth_2_377 -1e0
 th_2_377 absp_2_377 1e0
 th_2_377 absm_2_377 -1e0
 da_2_377 dda_2_376 1e0
 da_2_377 dth_2_377 1.382309853962949e-6
 da_2_377 dda_2_377 -1e0
 t_2_377 COST 1e0
 t_2_377 absp_2_377 -1e0
 t_2_377 absm_2_377 -1e0
 th_2_378 dth_2_377 1e0
 th_2_378 dth_2_378 -1e0
 th_2_378 absp_2_378 1e0
 th_2_378 absm_2_378 -1e0
 da_2_378 dda_2_377 1e0
 da_2_378 dth_2_378 1.382309853962949e-6
 da_2_378 dda_2_378 -1e0
 t_2_378 COST 1e0
 t_2_378 absp_2_378 -1e0
 t_2_378 absm_2_378 -1e0
 th_2_379 dth_2_378 1e0
 th_2_379 dth_2_379 -1e0
 th_2_379 absp_2_379 1e0
 th_2_379 absm_2_379 -1e0
 da_2_379 dda_2_378 1e0
 da_2_379 dth_2_379 1.382309853962949e-6
 da_2_379 dda_2_379 -1e0
 t_2_379 COST 1e0
 t_2_379 absp_2_379 -1e0
 t_2_379 absm_2_379 -1e0
 th_2_380 dth_2_379 1e0
 th_2_380 dth_2_380 -1e0
 th_2_380 absp_2_380 1e0
 th_2_380 absm_2_380 -1e0
 da_2_380 dda_2_379 1e0
 da_2_380 dth_2_380 1.382309853962949e-6
 da_2_380 dda_2_380 -1e0
 t_2_380 COST 1e0
 t_2_380 absp_2_380 -1e0
 t_2_380 absm_2_380 -1e0
 th_2_381 dth_2_380 1e0
 th_2_381 dth_2_381 -1e0
 th_2_381 absp_2_381 1e0
 th_2_381 absm_2_381 -1e0
 da_2_381 dda_2_380 1e0
 da_2_381 dth_2_381 1.382309853962949e-6
 da_2_381 dda_2_381 -1e0
 t_2_381 COST 1e0
 t_2_381 absp_2_381 -1e0
 t_2_381 absm_2_381 -1e0
 th_2_382 dth_2_381 1e0
 th_2_382 dth_2_382 -1e0
 th_2_382 absp_2_382 1e0
 th_2_382 absm_2_382 -1e0
 da_2_382 dda_2_381 1e0
 da_2_382 dth_2_382 1.382309853962949e-6
 da_2_382 dda_2_382 -1e0
 t_2_382 COST 1e0
 t_2_382 absp_2_382 -1e0
 t_2_382 absm_2_382 -1e0
 th_2_383 dth_2_382 1e0
 th_2_383 dth_2_383 -1e0
 th_2_383 absp_2_383 1e0
 th_2_383 absm_2_383 -1e0
 da_2_383 dda_2_382 1e0
 da_2_383 dth_2_383 1.382309853962949e-6
 da_2_383 dda_2_383 -1e0
 t_2_383 COST 1e0
 t_2_383 absp_2_383 -1e0
 t_2_383 absm_2_383 -1e0
 th_2_384 dth_2_383 1e0
 th_2_384 dth_2_384 -1e0
 th_2_384 absp_2_384 1e0
 th_2_384 absm_2_384 -1e0
 da_2_384 dda_2_383 1e0
 da_2_384 dth_2_384 1.382309853962949e-6
 da_2_384 dda_2_384 -1e0
 t_2_384 COST 1e0
 t_2_384 absp_2_384 -1e0
 t_2_384 absm_2_384 -1e0
 th_2_385 dth_2_384 1e0
 th_2_385 dth_2_385 -1e0
 th_2_385 absp_2_385 1e0
 th_2_385 absm_2_385 -1e0
 da_2_385 dda_2_384 1e0
 da_2_385 dth_2_385 1.382309853962949e-6
 da_2_385 dda_2_385 -1e0
 t_2_385 COST 1e0
 t_2_385 absp_2_385 -1e0
 t_2_385 absm_2_385 -1e0
 th_2_386 dth_2_385 1e0
 th_2_386 dth_2_386 -1e0
 th_2_386 absp_2_386 1e0
 th_2_386 absm_2_386 -1e0
 da_2_386 dda_2_385 1e0
 da_2_386 dth_2_386 1.382309853962949e-6
 da_2_386 dda_2_386 -1e0
 t_2_386 COST 1e0
 t_2_386 absp_2_386 -1e0
 t_2_386 absm_2_386 -1e0
 th_2_387 dth_2_386 1e0
 th_2_387 dth_2_387 -1e0
 th_2_387 absp_2_387 1e0
 th_2_387 absm_2_387 -1e0
 da_2_387 dda_2_386 1e0
 da_2_387 dth_2_387 1.382309853962949e-6
 da_2_387 dda_2_387 -1e0
 t_2_387 COST 1e0
 t_2_387 absp_2_387 -1e0
 t_2_387 absm_2_387 -1e0
 th_2_388 dth_2_387 1e0
 th_2_388 dth_2_388 -1e0
 th_2_388 absp_2_388 1e0
 th_2_388 absm_2_388 -1e0
 da_2_388 dda_2_387 1e0
 da_2_388 dth_2_388 1.382309853962949e-6
 da_2_388 dda_2_388 -1e0
 t_2_388 COST 1e0
 t_2_388 absp_2_388 -1e0
 t_2_388 absm_2_388 -1e0
 th_2_389 dth_2_388 1e0
 th_2_389 dth_2_389 -1e0
 th_2_389 absp_2_389 1e0
 th_2_389 absm_2_389 -1e0
 da_2_389 dda_2_388 1e0
 da_2_389 dth_2_389 1.382309853962949e-6
 da_2_389 dda_2_389 -1e0
 t_2_389 COST 1e0
 t_2_389 absp_2_389 -1e0
 t_2_389 absm_2_389 -1e0
 th_2_390 dth_2_389 1e0
 th_2_390 dth_2_390 -1e0
 th_2_390 absp_2_390 1e0
 th_2_390 absm_2_390 -1e0
 da_2_390 dda_2_389 1e0
 da_2_390 dth_2_390 1.382309853962949e-6
 da_2_390 dda_2_390 -1e0
 t_2_390 COST 1e0
 t_2_390 absp_2_390 -1e0
 t_2_390 absm_2_390 -1e0
 th_2_391 dth_2_390 1e0
 th_2_391 dth_2_391 -1e0
 th_2_391 absp_2_391 1e0
 th_2_391 absm_2_391 -1e0
 da_2_391 dda_2_390 1e0
 da_2_391 dth_2_391 1.382309853962949e-6
 da_2_391 dda_2_391 -1e0
 t_2_391 COST 1e0
 t_2_391 absp_2_391 -1e0
 t_2_391 absm_2_391 -1e0
 th_2_392 dth_2_391 1e0
 th_2_392 dth_2_392 -1e0
 th_2_392 absp_2_392 1e0
 th_2_392 absm_2_392 -1e0
 da_2_392 dda_2_391 1e0
 da_2_392 dth_2_392 1.382309853962949e-6
 da_2_392 dda_2_392 -1e0
 t_2_392 COST 1e0
 t_2_392 absp_2_392 -1e0
 t_2_392 absm_2_392 -1e0
 th_2_393 dth_2_392 1e0
 th_2_393 dth_2_393 -1e0
 th_2_393 absp_2_393 1e0
 th_2_393 absm_2_393 -1e0
 da_2_393 dda_2_392 1e0
 da_2_393 dth_2_393 1.382309853962949e-6
 da_2_393 dda_2_393 -1e0
 t_2_393 COST 1e0
 t_2_393 absp_2_393 -1e0
 t_2_393 absm_2_393 -1e0
 th_2_394 dth_2_393 1e0
 th_2_394 dth_2_394 -1e0
 th_2_394 absp_2_394 1e0
 th_2_394 absm_2_394 -1e0
 da_2_394 dda_2_393 1e0
 da_2_394 dth_2_394 1.382309853962949e-6
 da_2_394 dda_2_394 -1e0
 t_2_394 COST 1e0
 t_2_394 absp_2_394 -1e0
 t_2_394 absm_2_394 -1e0
 th_2_395 dth_2_394 1e0
 th_2_395 dth_2_395 -1e0
 th_2_395 absp_2_395 1e0
 th_2_395 absm_2_395 -1e0
 da_2_395 dda_2_394 1e0
 da_2_395 dth_2_395 1.382309853962949e-6
 da_2_395 dda_2_395 -1e0
 t_2_395 COST 1e0
 t_2_395 absp_2_395 -1e0
 t_2_395 absm_2_395 -1e0
 th_2_396 dth_2_395 1e0
 th_2_396 dth_2_396 -1e0
 th_2_396 absp_2_396 1e0
 th_2_396 absm_2_396 -1e0
 da_2_396 dda_2_395 1e0
 da_2_396 dth_2_396 1.382309853962949e-6
 da_2_396 dda_2_396 -1e0
 t_2_396 COST 1e0
 t_2_396 absp_2_396 -1e0
 t_2_396 absm_2_396 -1e0
 th_2_397 dth_2_396 1e0
 th_2_397 dth_2_397 -1e0
 th_2_397 absp_2_397 1e0
 th_2_397 absm_2_397 -1e0
 da_2_397 dda_2_396 1e0
 da_2_397 dth_2_397 1.382309853962949e-6
 da_2_397 dda_2_397 -1e0
 t_2_397 COST 1e0
 t_2_397 absp_2_397 -1e0
 t_2_397 absm_2_397 -1e0
 th_2_398 dth_2_397 1e0
 th_2_398 dth_2_398 -1e0
 th_2_398 absp_2_398 1e0
 th_2_398 absm_2_398 -1e0
 da_2_398 dda_2_397 1e0
 da_2_398 dth_2_398 1.382309853962949e-6
 da_2_398 dda_2_398 -1e0
 t_2_398 COST 1e0
 t_2_398 absp_2_398 -1e0
 t_2_398 absm_2_398 -1e0
 th_2_399 dth_2_398 1e0
 th_2_399 dth_2_399 -1e0
 th_2_399 absp_2_399 1e0
 th_2_399 absm_2_399 -1e0
 da_2_399 dda_2_398 1e0
 da_2_399 dth_2_399 1.382309853962949e-6
 da_2_399 dda_2_399 -1e0
 t_2_399 COST 1e0
 t_2_399 absp_2_399 -1e0
 t_2_399 absm_2_399 -1e0
 th_2_400 dth_2_399 1e0
 th_2_400 dth_2_400 -1e0
 th_2_400 absp_2_400 1e0
 th_2_400 absm_2_400 -1e0
 da_2_400 dda_2_399 1e0
 da_2_400 dth_2_400 1.382309853962949e-6
 da_2_400 dda_2_400 -1e0
 t_2_400 COST 1e0
 t_2_400 absp_2_400 -1e0
 t_2_400 absm_2_400 -1e0
 th_2_401 dth_2_400 1e0
 th_2_401 dth_2_401 -1e0
 th_2_401 absp_2_401 1e0
 th_2_401 absm_2_401 -1e0
 da_2_401 dda_2_400 1e0
 da_2_401 dth_2_401 1.382309853962949e-6
 da_2_401 dda_2_401 -1e0
 t_2_401 COST 1e0
 t_2_401 absp_2_401 -1e0
 t_2_401 absm_2_401 -1e0
 th_2_402 dth_2_401 1e0
 th_2_402 dth_2_402 -1e0
 th_2_402 absp_2_402 1e0
 th_2_402 absm_2_402 -1e0
 da_2_402 dda_2_401 1e0
 da_2_402 dth_2_402 1.382309853962949e-6
 da_2_402 dda_2_402 -1e0
 t_2_402 COST 1e0
 t_2_402 absp_2_402 -1e0
 t_2_402 absm_2_402 -1e0
 th_2_403 dth_2_402 1e0
 th_2_403 dth_2_403 -1e0
 th_2_403 absp_2_403 1e0
 th_2_403 absm_2_403 -1e0
 da_2_403 dda_2_402 1e0
 da_2_403 dth_2_403 1.382309853962949e-6
 da_2_403 dda_2_403 -1e0
 t_2_403 COST 1e0
 t_2_403 absp_2_403 -1e0
 t_2_403 absm_2_403 -1e0
 th_2_404 dth_2_403 1e0
 th_2_404 dth_2_404 -1e0
 th_2_404 absp_2_404 1e0
 th_2_404 absm_2_404 -1e0
 da_2_404 dda_2_403 1e0
 da_2_404 dth_2_404 1.382309853962949e-6
 da_2_404 dda_2_404 -1e0
 t_2_404 COST 1e0
 t_2_404 absp_2_404 -1e0
 t_2_404 absm_2_404 -1e0
 th_2_405 dth_2_404 1e0
 th_2_405 dth_2_405 -1e0
 th_2_405 absp_2_405 1e0
 th_2_405 absm_2_405 -1e0
 da_2_405 dda_2_404 1e0
 da_2_405 dth_2_405 1.382309853962949e-6
 da_2_405 dda_2_405 -1e0
 t_2_405 COST 1e0
 t_2_405 absp_2_405 -1e0
 t_2_405 absm_2_405 -1e0
 th_2_406 dth_2_405 1e0
 th_2_406 dth_2_406 -1e0
 th_2_406 absp_2_406 1e0
 th_2_406 absm_2_406 -1e0
 da_2_406 dda_2_405 1e0
 da_2_406 dth_2_406 1.382309853962949e-6
 da_2_406 dda_2_406 -1e0
 t_2_406 COST 1e0
 t_2_406 absp_2_406 -1e0
 t_2_406 absm_2_406 -1e0
 th_2_407 dth_2_406 1e0
 th_2_407 dth_2_407 -1e0
 th_2_407 absp_2_407 1e0
 th_2_407 absm_2_407 -1e0
 da_2_407 dda_2_406 1e0
 da_2_407 dth_2_407 1.382309853962949e-6
 da_2_407 dda_2_407 -1e0
 t_2_407 COST 1e0
 t_2_407 absp_2_407 -1e0
 t_2_407 absm_2_407 -1e0
 th_2_408 dth_2_407 1e0
 th_2_408 dth_2_408 -1e0
 th_2_408 absp_2_408 1e0
 th_2_408 absm_2_408 -1e0
 da_2_408 dda_2_407 1e0
 da_2_408 dth_2_408 1.382309853962949e-6
 da_2_408 dda_2_408 -1e0
 t_2_408 COST 1e0
 t_2_408 absp_2_408 -1e0
 t_2_408 absm_2_408 -1e0
 th_2_409 dth_2_408 1e0
 th_2_409 dth_2_409 -1e0
 th_2_409 absp_2_409 1e0
 th_2_409 absm_2_409 -1e0
 da_2_409 dda_2_408 1e0
 da_2_409 dth_2_409 1.382309853962949e-6
 da_2_409 dda_2_409 -1e0
 t_2_409 COST 1e0
 t_2_409 absp_2_409 -1e0
 t_2_409 absm_2_409 -1e0
 th_2_410 dth_2_409 1e0
 th_2_410 dth_2_410 -1e0
 th_2_410 absp_2_410 1e0
 th_2_410 absm_2_410 -1e0
 da_2_410 dda_2_409 1e0
 da_2_410 dth_2_410 1.382309853962949e-6
 da_2_410 dda_2_410 -1e0
 t_2_410 COST 1e0
 t_2_410 absp_2_410 -1e0
 t_2_410 absm_2_410 -1e0
 th_2_411 dth_2_410 1e0
 th_2_411 dth_2_411 -1e0
 th_2_411 absp_2_411 1e0
 th_2_411 absm_2_411 -1e0
 da_2_411 dda_2_410 1e0
 da_2_411 dth_2_411 1.382309853962949e-6
 da_2_411 dda_2_411 -1e0
 t_2_411 COST 1e0
 t_2_411 absp_2_411 -1e0
 t_2_411 absm_2_411 -1e0
 th_2_412 dth_2_411 1e0
 th_2_412 dth_2_412 -1e0
 th_2_412 absp_2_412 1e0
 th_2_412 absm_2_412 -1e0
 da_2_412 dda_2_411 1e0
 da_2_412 dth_2_412 1.382309853962949e-6
 da_2_412 dda_2_412 -1e0
 t_2_412 COST 1e0
 t_2_412 absp_2_412 -1e0
 t_2_412 absm_2_412 -1e0
 th_2_413 dth_2_412 1e0
 th_2_413 dth_2_413 -1e0
 th_2_413 absp_2_413 1e0
 th_2_413 absm_2_413 -1e0
 da_2_413 dda_2_412 1e0
 da_2_413 dth_2_413 1.382309853962949e-6
 da_2_413 dda_2_413 -1e0
 t_2_413 COST 1e0
 t_2_413 absp_2_413 -1e0
 t_2_413 absm_2_413 -1e0
 th_2_414 dth_2_413 1e0
 th_2_414 dth_2_414 -1e0
 th_2_414 absp_2_414 1e0
 th_2_414 absm_2_414 -1e0
 da_2_414 dda_2_413 1e0
 da_2_414 dth_2_414 1.382309853962949e-6
 da_2_414 dda_2_414 -1e0
 t_2_414 COST 1e0
 t_2_414 absp_2_414 -1e0
 t_2_414 absm_2_414 -1e0
 th_2_415 dth_2_414 1e0
 th_2_415 dth_2_415 -1e0
 th_2_415 absp_2_415 1e0
 th_2_415 absm_2_415 -1e0
 da_2_415 dda_2_414 1e0
 da_2_415 dth_2_415 1.382309853962949e-6
 da_2_415 dda_2_415 -1e0
 t_2_415 COST 1e0
 t_2_415 absp_2_415 -1e0
 t_2_415 absm_2_415 -1e0
 th_2_416 dth_2_415 1e0
 th_2_416 dth_2_416 -1e0
 th_2_416 absp_2_416 1e0
 th_2_416 absm_2_416 -1e0
 da_2_416 dda_2_415 1e0
 da_2_416 dth_2_416 1.382309853962949e-6
 da_2_416 dda_2_416 -1e0
 t_2_416 COST 1e0
 t_2_416 absp_2_416 -1e0
 t_2_416 absm_2_416 -1e0
 th_2_417 dth_2_416 1e0
 th_2_417 dth_2_417 -1e0
 th_2_417 absp_2_417 1e0
 th_2_417 absm_2_417 -1e0
 da_2_417 dda_2_416 1e0
 da_2_417 dth_2_417 1.382309853962949e-6
 da_2_417 dda_2_417 -1e0
 t_2_417 COST 1e0
 t_2_417 absp_2_417 -1e0
 t_2_417 absm_2_417 -1e0
 th_2_418 dth_2_417 1e0
 th_2_418 dth_2_418 -1e0
 th_2_418 absp_2_418 1e0
 th_2_418 absm_2_418 -1e0
 da_2_418 dda_2_417 1e0
 da_2_418 dth_2_418 1.382309853962949e-6
 da_2_418 dda_2_418 -1e0
 t_2_418 COST 1e0
 t_2_418 absp_2_418 -1e0
 t_2_418 absm_2_418 -1e0
 th_2_419 dth_2_418 1e0
 th_2_419 dth_2_419 -1e0
 th_2_419 absp_2_419 1e0
 th_2_419 absm_2_419 -1e0
 da_2_419 dda_2_418 1e0
 da_2_419 dth_2_419 1.382309853962949e-6
 da_2_419 dda_2_419 -1e0
 t_2_419 COST 1e0
 t_2_419 absp_2_419 -1e0
 t_2_419 absm_2_419 -1e0
 th_2_420 dth_2_419 1e0
 th_2_420 dth_2_420 -1e0
 th_2_420 absp_2_420 1e0
 th_2_420 absm_2_420 -1e0
 da_2_420 dda_2_419 1e0
 da_2_420 dth_2_420 1.382309853962949e-6
 da_2_420 dda_2_420 -1e0
 t_2_420 COST 1e0
 t_2_420 absp_2_420 -1e0
 t_2_420 absm_2_420 -1e0
 th_2_421 dth_2_420 1e0
 th_2_421 dth_2_421 -1e0
 th_2_421 absp_2_421 1e0
 th_2_421 absm_2_421 -1e0
 da_2_421 dda_2_420 1e0
 da_2_421 dth_2_421 1.382309853962949e-6
 da_2_421 dda_2_421 -1e0
 t_2_421 COST 1e0
 t_2_421 absp_2_421 -1e0
 t_2_421 absm_2_421 -1e0
 th_2_422 dth_2_421 1e0
 th_2_422 dth_2_422 -1e0
 th_2_422 absp_2_422 1e0
 th_2_422 absm_2_422 -1e0
 da_2_422 dda_2_421 1e0
 da_2_422 dth_2_422 1.382309853962949e-6
 da_2_422 dda_2_422 -1e0
 t_2_422 COST 1e0
 t_2_422 absp_2_422 -1e0
 t_2_422 absm_2_422 -1e0
 th_2_423 dth_2_422 1e0
 th_2_423 dth_2_423 -1e0
 th_2_423 absp_2_423 1e0
 th_2_423 absm_2_423 -1e0
 da_2_423 dda_2_422 1e0
 da_2_423 dth_2_423 1.382309853962949e-6
 da_2_423 dda_2_423 -1e0
 t_2_423 COST 1e0
 t_2_423 absp_2_423 -1e0
 t_2_423 absm_2_423 -1e0
 th_2_424 dth_2_423 1e0
 th_2_424 dth_2_424 -1e0
 th_2_424 absp_2_424 1e0
 th_2_424 absm_2_424 -1e0
 da_2_424 dda_2_423 1e0
 da_2_424 dth_2_424 1.382309853962949e-6
 da_2_424 dda_2_424 -1e0
 t_2_424 COST 1e0
 t_2_424 absp_2_424 -1e0
 t_2_424 absm_2_424 -1e0
 th_2_425 dth_2_424 1e0
 th_2_425 dth_2_425 -1e0
 th_2_425 absp_2_425 1e0
 th_2_425 absm_2_425 -1e0
 da_2_425 dda_2_424 1e0
 da_2_425 dth_2_425 1.382309853962949e-6
 da_2_425 dda_2_425 -1e0
 t_2_425 COST 1e0
 t_2_425 absp_2_425 -1e0
 t_2_425 absm_2_425 -1e0
 th_2_426 dth_2_425 1e0
 th_2_426 dth_2_426 -1e0
 th_2_426 absp_2_426 1e0
 th_2_426 absm_2_426 -1e0
 da_2_426 dda_2_425 1e0
 da_2_426 dth_2_426 1.382309853962949e-6
 da_2_426 dda_2_426 -1e0
 t_2_426 COST 1e0
 t_2_426 absp_2_426 -1e0
 t_2_426 absm_2_426 -1e0
 th_2_427 dth_2_426 1e0
 th_2_427 dth_2_427 -1e0
 th_2_427 absp_2_427 1e0
 th_2_427 absm_2_427 -1e0
 da_2_427 dda_2_426 1e0
 da_2_427 dth_2_427 1.382309853962949e-6
 da_2_427 dda_2_427 -1e0
 t_2_427 COST 1e0
 t_2_427 absp_2_427 -1e0
 t_2_427 absm_2_427 -1e0
 th_2_428 dth_2_427 1e0
 th_2_428 dth_2_428 -1e0
 th_2_428 absp_2_428 1e0
 th_2_428 absm_2_428 -1e0
 da_2_428 dda_2_427 1e0
 da_2_428 dth_2_428 1.382309853962949e-6
 da_2_428 dda_2_428 -1e0
 t_2_428 COST 1e0
 t_2_428 absp_2_428 -1e0
 t_2_428 absm_2_428 -1e0
 th_2_429 dth_2_428 1e0
 th_2_429 dth_2_429 -1e0
 th_2_429 absp_2_429 1e0
 th_2_429 absm_2_429 -1e0
 da_2_429 dda_2_428 1e0
 da_2_429 dth_2_429 1.382309853962949e-6
 da_2_429 dda_2_429 -1e0
 t_2_429 COST 1e0
 t_2_429 absp_2_429 -1e0
 t_2_429 absm_2_429 -1e0
 th_2_430 dth_2_429 1e0
 th_2_430 dth_2_430 -1e0
 th_2_430 absp_2_430 1e0
 th_2_430 absm_2_430 -1e0
 da_2_430 dda_2_429 1e0
 da_2_430 dth_2_430 1.382309853962949e-6
 da_2_430 dda_2_430 -1e0
 t_2_430 COST 1e0
 t_2_430 absp_2_430 -1e0
 t_2_430 absm_2_430 -1e0
 th_2_431 dth_2_430 1e0
 th_2_431 dth_2_431 -1e0
 th_2_431 absp_2_431 1e0
 th_2_431 absm_2_431 -1e0
 da_2_431 dda_2_430 1e0
 da_2_431 dth_2_431 1.382309853962949e-6
 da_2_431 dda_2_431 -1e0
 t_2_431 COST 1e0
 t_2_431 absp_2_431 -1e0
 t_2_431 absm_2_431 -1e0
 th_2_432 dth_2_431 1e0
 th_2_432 dth_2_432 -1e0
 th_2_432 absp_2_432 1e0
 th_2_432 absm_2_432 -1e0
 da_2_432 dda_2_431 1e0
 da_2_432 dth_2_432 1.382309853962949e-6
 da_2_432 dda_2_432 -1e0
 t_2_432 COST 1e0
 t_2_432 absp_2_432 -1e0
 t_2_432 absm_2_432 -1e0
 th_2_433 dth_2_432 1e0
 th_2_433 dth_2_433 -1e0
 th_2_433 absp_2_433 1e0
 th_2_433 absm_2_433 -1e0
 da_2_433 dda_2_432 1e0
 da_2_433 dth_2_433 1.382309853962949e-6
 da_2_433 dda_2_433 -1e0
 t_2_433 COST 1e0
 t_2_433 absp_2_433 -1e0
 t_2_433 absm_2_433 -1e0
 th_2_434 dth_2_433 1e0
 th_2_434 dth_2_434 -1e0
 th_2_434 absp_2_434 1e0
 th_2_434 absm_2_434 -1e0
 da_2_434 dda_2_433 1e0
 da_2_434 dth_2_434 1.382309853962949e-6
 da_2_434 dda_2_434 -1e0
 t_2_434 COST 1e0
 t_2_434 absp_2_434 -1e0
 t_2_434 absm_2_434 -1e0
 th_2_435 dth_2_434 1e0
 th_2_435 dth_2_435 -1e0
 th_2_435 absp_2_435 1e0
 th_2_435 absm_2_435 -1e0
 da_2_435 dda_2_434 1e0
 da_2_435 dth_2_435 1.382309853962949e-6
 da_2_435 dda_2_435 -1e0
 t_2_435 COST 1e0
 t_2_435 absp_2_435 -1e0
 t_2_435 absm_2_435 -1e0
 th_2_436 dth_2_435 1e0
 th_2_436 dth_2_436 -1e0
 th_2_436 absp_2_436 1e0
 th_2_436 absm_2_436 -1e0
 da_2_436 dda_2_435 1e0
 da_2_436 dth_2_436 1.382309853962949e-6
 da_2_436 dda_2_436 -1e0
 t_2_436 COST 1e0
 t_2_436 absp_2_436 -1e0
 t_2_436 absm_2_436 -1e0
 th_2_437 dth_2_436 1e0
 th_2_437 dth_2_437 -1e0
 th_2_437 absp_2_437 1e0
 th_2_437 absm_2_437 -1e0
 da_2_437 dda_2_436 1e0
 da_2_437 dth_2_437 1.382309853962949e-6
 da_2_437 dda_2_437 -1e0
 t_2_437 COST 1e0
 t_2_437 absp_2_437 -1e0
 t_2_437 absm_2_437 -1e0
 th_2_438 dth_2_437 1e0
 th_2_438 dth_2_438 -1e0
 th_2_438 absp_2_438 1e0
 th_2_438 absm_2_438 -1e0
 da_2_438 dda_2_437 1e0
 da_2_438 dth_2_438 1.382309853962949e-6
 da_2_438 dda_2_438 -1e0
 t_2_438 COST 1e0
 t_2_438 absp_2_438 -1e0
 t_2_438 absm_2_438 -1e0
 th_2_439 dth_2_438 1e0
 th_2_439 dth_2_439 -1e0
 th_2_439 absp_2_439 1e0
 th_2_439 absm_2_439 -1e0
 da_2_439 dda_2_438 1e0
 da_2_439 dth_2_439 1.382309853962949e-6
 da_2_439 dda_2_439 -1e0
 t_2_439 COST 1e0
 t_2_439 absp_2_439 -1e0
 t_2_439 absm_2_439 -1e0
 th_2_440 dth_2_439 1e0
 th_2_440 dth_2_440 -1e0
 th_2_440 absp_2_440 1e0
 th_2_440 absm_2_440 -1e0
 da_2_440 dda_2_439 1e0
 da_2_440 dth_2_440 1.382309853962949e-6
 da_2_440 dda_2_440 -1e0
 t_2_440 COST 1e0
 t_2_440 absp_2_440 -1e0
 t_2_440 absm_2_440 -1e0
 th_2_441 dth_2_440 1e0
 th_2_441 dth_2_441 -1e0
 th_2_441 absp_2_441 1e0
 th_2_441 absm_2_441 -1e0
 da_2_441 dda_2_440 1e0
 da_2_441 dth_2_441 1.382309853962949e-6
 da_2_441 dda_2_441 -1e0
 t_2_441 COST 1e0
 t_2_441 absp_2_441 -1e0
 t_2_441 absm_2_441 -1e0
 th_2_442 dth_2_441 1e0
 th_2_442 dth_2_442 -1e0
 th_2_442 absp_2_442 1e0
 th_2_442 absm_2_442 -1e0
 da_2_442 dda_2_441 1e0
 da_2_442 dth_2_442 1.382309853962949e-6
 da_2_442 dda_2_442 -1e0
 t_2_442 COST 1e0
 t_2_442 absp_2_442 -1e0
 t_2_442 absm_2_442 -1e0
 th_2_443 dth_2_442 1e0
 th_2_443 dth_2_443 -1e0
 th_2_443 absp_2_443 1e0
 th_2_443 absm_2_443 -1e0
 da_2_443 dda_2_442 1e0
 da_2_443 dth_2_443 1.382309853962949e-6
 da_2_443 dda_2_443 -1e0
 t_2_443 COST 1e0
 t_2_443 absp_2_443 -1e0
 t_2_443 absm_2_443 -1e0
 th_2_444 dth_2_443 1e0
 th_2_444 dth_2_444 -1e0
 th_2_444 absp_2_444 1e0
 th_2_444 absm_2_444 -1e0
 da_2_444 dda_2_443 1e0
 da_2_444 dth_2_444 1.382309853962949e-6
 da_2_444 dda_2_444 -1e0
 t_2_444 COST 1e0
 t_2_444 absp_2_444 -1e0
 t_2_444 absm_2_444 -1e0
 th_2_445 dth_2_444 1e0
 th_2_445 dth_2_445 -1e0
 th_2_445 absp_2_445 1e0
 th_2_445 absm_2_445 -1e0
 da_2_445 dda_2_444 1e0
 da_2_445 dth_2_445 1.382309853962949e-6
 da_2_445 dda_2_445 -1e0
 t_2_445 COST 1e0
 t_2_445 absp_2_445 -1e0
 t_2_445 absm_2_445 -1e0
 th_2_446 dth_2_445 1e0
 th_2_446 dth_2_446 -1e0
 th_2_446 absp_2_446 1e0
 th_2_446 absm_2_446 -1e0
 da_2_446 dda_2_445 1e0
 da_2_446 dth_2_446 1.382309853962949e-6
 da_2_446 dda_2_446 -1e0
 t_2_446 COST 1e0
 t_2_446 absp_2_446 -1e0
 t_2_446 absm_2_446 -1e0
 th_2_447 dth_2_446 1e0
 th_2_447 dth_2_447 -1e0
 th_2_447 absp_2_447 1e0
 th_2_447 absm_2_447 -1e0
 da_2_447 dda_2_446 1e0
 da_2_447 dth_2_447 1.382309853962949e-6
 da_2_447 dda_2_447 -1e0
 t_2_447 COST 1e0
 t_2_447 absp_2_447 -1e0
 t_2_447 absm_2_447 -1e0
 th_2_448 dth_2_447 1e0
 th_2_448 dth_2_448 -1e0
 th_2_448 absp_2_448 1e0
 th_2_448 absm_2_448 -1e0
 da_2_448 dda_2_447 1e0
 da_2_448 dth_2_448 1.382309853962949e-6
 da_2_448 dda_2_448 -1e0
 t_2_448 COST 1e0
 t_2_448 absp_2_448 -1e0
 t_2_448 absm_2_448 -1e0
 th_2_449 dth_2_448 1e0
 th_2_449 dth_2_449 -1e0
 th_2_449 absp_2_449 1e0
 th_2_449 absm_2_449 -1e0
 da_2_449 dda_2_448 1e0
 da_2_449 dth_2_449 1.382309853962949e-6
 da_2_449 dda_2_449 -1e0
 t_2_449 COST 1e0
 t_2_449 absp_2_449 -1e0
 t_2_449 absm_2_449 -1e0
 th_2_450 dth_2_449 1e0
 th_2_450 dth_2_450 -1e0
 th_2_450 absp_2_450 1e0
 th_2_450 absm_2_450 -1e0
 da_2_450 dda_2_449 1e0
 da_2_450 dth_2_450 1.382309853962949e-6
 da_2_450 dda_2_450 -1e0
 t_2_450 COST 1e0
 t_2_450 absp_2_450 -1e0
 t_2_450 absm_2_450 -1e0
 th_2_451 dth_2_450 1e0
 th_2_451 dth_2_451 -1e0
 th_2_451 absp_2_451 1e0
 th_2_451 absm_2_451 -1e0
 da_2_451 dda_2_450 1e0
 da_2_451 dth_2_451 1.382309853962949e-6
 da_2_451 dda_2_451 -1e0
 t_2_451 COST 1e0
 t_2_451 absp_2_451 -1e0
 t_2_451 absm_2_451 -1e0
 th_2_452 dth_2_451 1e0
 th_2_452 dth_2_452 -1e0
 th_2_452 absp_2_452 1e0
 th_2_452 absm_2_452 -1e0
 da_2_452 dda_2_451 1e0
 da_2_452 dth_2_452 1.382309853962949e-6
 da_2_452 dda_2_452 -1e0
 t_2_452 COST 1e0
 t_2_452 absp_2_452 -1e0
 t_2_452 absm_2_452 -1e0
 th_2_453 dth_2_452 1e0
 th_2_453 dth_2_453 -1e0
 th_2_453 absp_2_453 1e0
 th_2_453 absm_2_453 -1e0
 da_2_453 dda_2_452 1e0
 da_2_453 dth_2_453 1.382309853962949e-6
 da_2_453 dda_2_453 -1e0
 t_2_453 COST 1e0
 t_2_453 absp_2_453 -1e0
 t_2_453 absm_2_453 -1e0
 th_2_454 dth_2_453 1e0
 th_2_454 dth_2_454 -1e0
 th_2_454 absp_2_454 1e0
 th_2_454 absm_2_454 -1e0
 da_2_454 dda_2_453 1e0
 da_2_454 dth_2_454 1.382309853962949e-6
 da_2_454 dda_2_454 -1e0
 t_2_454 COST 1e0
 t_2_454 absp_2_454 -1e0
 t_2_454 absm_2_454 -1e0
 th_2_455 dth_2_454 1e0
 th_2_455 dth_2_455 -1e0
 th_2_455 absp_2_455 1e0
 th_2_455 absm_2_455 -1e0
 da_2_455 dda_2_454 1e0
 da_2_455 dth_2_455 1.382309853962949e-6
 da_2_455 dda_2_455 -1e0
 t_2_455 COST 1e0
 t_2_455 absp_2_455 -1e0
 t_2_455 absm_2_455 -1e0
 th_2_456 dth_2_455 1e0
 th_2_456 dth_2_456 -1e0
 th_2_456 absp_2_456 1e0
 th_2_456 absm_2_456 -1e0
 da_2_456 dda_2_455 1e0
 da_2_456 dth_2_456 1.382309853962949e-6
 da_2_456 dda_2_456 -1e0
 t_2_456 COST 1e0
 t_2_456 absp_2_456 -1e0
 t_2_456 absm_2_456 -1e0
 th_2_457 dth_2_456 1e0
 th_2_457 dth_2_457 -1e0
 th_2_457 absp_2_457 1e0
 th_2_457 absm_2_457 -1e0
 da_2_457 dda_2_456 1e0
 da_2_457 dth_2_457 1.382309853962949e-6
 da_2_457 dda_2_457 -1e0
 t_2_457 COST 1e0
 t_2_457 absp_2_457 -1e0
 t_2_457 absm_2_457 -1e0
 th_2_458 dth_2_457 1e0
 th_2_458 dth_2_458 -1e0
 th_2_458 absp_2_458 1e0
 th_2_458 absm_2_458 -1e0
 da_2_458 dda_2_457 1e0
 da_2_458 dth_2_458 1.382309853962949e-6
 da_2_458 dda_2_458 -1e0
 t_2_458 COST 1e0
 t_2_458 absp_2_458 -1e0
 t_2_458 absm_2_458 -1e0
 th_2_459 dth_2_458 1e0
 th_2_459 dth_2_459 -1e0
 th_2_459 absp_2_459 1e0
 th_2_459 absm_2_459 -1e0
 da_2_459 dda_2_458 1e0
 da_2_459 dth_2_459 1.382309853962949e-6
 da_2_459 dda_2_459 -1e0
 t_2_459 COST 1e0
 t_2_459 absp_2_459 -1e0
 t_2_459 absm_2_459 -1e0
 th_2_460 dth_2_459 1e0
 th_2_460 absp_2_460 1e0
 th_2_460 absm_2_460 -1e0
 da_2_460 dda_2_459 1e0
 t_2_460 COST 1e0
 t_2_460 absp_2_460 -1e0
 t_2_460 absm_2_460 -1e0
RHS
 RHS absp_2_2 1.5707963267948966e0
 RHS absm_2_2 -1.5707963267948966e0
 RHS absp_2_3 1.5707963267948966e0
 RHS absm_2_3 -1.5707963267948966e0
 RHS absp_2_4 1.5707963267948966e0
 RHS absm_2_4 -1.5707963267948966e0
 RHS absp_2_5 1.5707963267948966e0
 RHS absm_2_5 -1.5707963267948966e0
 RHS absp_2_6 1.5707963267948966e0
 RHS absm_2_6 -1.5707963267948966e0
 RHS absp_2_7 1.5707963267948966e0
 RHS absm_2_7 -1.5707963267948966e0
 RHS absp_2_8 1.5707963267948966e0
 RHS absm_2_8 -1.5707963267948966e0
 RHS absp_2_9 1.5707963267948966e0
 RHS absm_2_9 -1.5707963267948966e0
 RHS absp_2_10 1.5707963267948966e0
 RHS absm_2_10 -1.5707963267948966e0
 RHS absp_2_11 1.5707963267948966e0
 RHS absm_2_11 -1.5707963267948966e0
 RHS absp_2_12 1.5707963267948966e0
 RHS absm_2_12 -1.5707963267948966e0
 RHS absp_2_13 1.5707963267948966e0
 RHS absm_2_13 -1.5707963267948966e0
 RHS absp_2_14 1.5707963267948966e0
 RHS absm_2_14 -1.5707963267948966e0
 RHS absp_2_15 1.5707963267948966e0
 RHS absm_2_15 -1.5707963267948966e0
 RHS absp_2_16 1.5707963267948966e0
 RHS absm_2_16 -1.5707963267948966e0
 RHS absp_2_17 1.5707963267948966e0
 RHS absm_2_17 -1.5707963267948966e0
 RHS absp_2_18 1.5707963267948966e0
 RHS absm_2_18 -1.5707963267948966e0
 RHS absp_2_19 1.5707963267948966e0
 RHS absm_2_19 -1.5707963267948966e0
 RHS absp_2_20 1.5707963267948966e0
 RHS absm_2_20 -1.5707963267948966e0
 RHS absp_2_21 1.5707963267948966e0
 RHS absm_2_21 -1.5707963267948966e0
 RHS absp_2_22 1.5707963267948966e0
 RHS absm_2_22 -1.5707963267948966e0
 RHS absp_2_23 1.5707963267948966e0
 RHS absm_2_23 -1.5707963267948966e0
 RHS absp_2_24 1.5707963267948966e0
 RHS absm_2_24 -1.5707963267948966e0
 RHS absp_2_25 1.5707963267948966e0
 RHS absm_2_25 -1.5707963267948966e0
 RHS absp_2_26 1.5707963267948966e0
 RHS absm_2_26 -1.5707963267948966e0
 RHS absp_2_27 1.5707963267948966e0
 RHS absm_2_27 -1.5707963267948966e0
 RHS absp_2_28 1.5707963267948966e0
 RHS absm_2_28 -1.5707963267948966e0
 RHS absp_2_29 1.5707963267948966e0
 RHS absm_2_29 -1.5707963267948966e0
 RHS absp_2_30 1.5707963267948966e0
 RHS absm_2_30 -1.5707963267948966e0
 RHS absp_2_31 1.5707963267948966e0
 RHS absm_2_31 -1.5707963267948966e0
 RHS absp_2_32 1.5707963267948966e0
 RHS absm_2_32 -1.5707963267948966e0
 RHS absp_2_33 1.5707963267948966e0
 RHS absm_2_33 -1.5707963267948966e0
 RHS absp_2_34 1.5707963267948966e0
 RHS absm_2_34 -1.5707963267948966e0
 RHS absp_2_35 1.5707963267948966e0
 RHS absm_2_35 -1.5707963267948966e0
 RHS absp_2_36 1.5707963267948966e0
 RHS absm_2_36 -1.5707963267948966e0
 RHS absp_2_37 1.5707963267948966e0
 RHS absm_2_37 -1.5707963267948966e0
 RHS absp_2_38 1.5707963267948966e0
 RHS absm_2_38 -1.5707963267948966e0
 RHS absp_2_39 1.5707963267948966e0
 RHS absm_2_39 -1.5707963267948966e0
 RHS absp_2_40 1.5707963267948966e0
 RHS absm_2_40 -1.5707963267948966e0
 RHS absp_2_41 1.5707963267948966e0
 RHS absm_2_41 -1.5707963267948966e0
 RHS absp_2_42 1.5707963267948966e0
 RHS absm_2_42 -1.5707963267948966e0
 RHS absp_2_43 1.5707963267948966e0
 RHS absm_2_43 -1.5707963267948966e0
 RHS absp_2_44 1.5707963267948966e0
 RHS absm_2_44 -1.5707963267948966e0
 RHS absp_2_45 1.5707963267948966e0
 RHS absm_2_45 -1.5707963267948966e0
 RHS absp_2_46 1.5707963267948966e0
 RHS absm_2_46 -1.5707963267948966e0
 RHS absp_2_47 1.5707963267948966e0
 RHS absm_2_47 -1.5707963267948966e0
 RHS absp_2_48 1.5707963267948966e0
 RHS absm_2_48 -1.5707963267948966e0
 RHS absp_2_49 1.5707963267948966e0
 RHS absm_2_49 -1.5707963267948966e0
 RHS absp_2_50 1.5707963267948966e0
 RHS absm_2_50 -1.5707963267948966e0
 RHS absp_2_51 1.5707963267948966e0
 RHS absm_2_51 -1.5707963267948966e0
 RHS absp_2_52 1.5707963267948966e0
 RHS absm_2_52 -1.5707963267948966e0
 RHS absp_2_53 1.5707963267948966e0
 RHS absm_2_53 -1.5707963267948966e0
 RHS absp_2_54 1.5707963267948966e0
 RHS absm_2_54 -1.5707963267948966e0
 RHS absp_2_55 1.5707963267948966e0
 RHS absm_2_55 -1.5707963267948966e0
 RHS absp_2_56 1.5707963267948966e0
 RHS absm_2_56 -1.5707963267948966e0
 RHS absp_2_57 1.5707963267948966e0
 RHS absm_2_57 -1.5707963267948966e0
 RHS absp_2_58 1.5707963267948966e0
 RHS absm_2_58 -1.5707963267948966e0
 RHS absp_2_59 1.5707963267948966e0
 RHS absm_2_59 -1.5707963267948966e0
 RHS absp_2_60 1.5707963267948966e0
 RHS absm_2_60 -1.5707963267948966e0
 RHS absp_2_61 1.5707963267948966e0
 RHS absm_2_61 -1.5707963267948966e0
 RHS absp_2_62 1.5707963267948966e0
 RHS absm_2_62 -1.5707963267948966e0
 RHS absp_2_63 1.5707963267948966e0
 RHS absm_2_63 -1.5707963267948966e0
 RHS absp_2_64 1.5707963267948966e0
 RHS absm_2_64 -1.5707963267948966e0
 RHS absp_2_65 1.5707963267948966e0
 RHS absm_2_65 -1.5707963267948966e0
 RHS absp_2_66 1.5707963267948966e0
 RHS absm_2_66 -1.5707963267948966e0
 RHS absp_2_67 1.5707963267948966e0
 RHS absm_2_67 -1.5707963267948966e0
 RHS absp_2_68 1.5707963267948966e0
 RHS absm_2_68 -1.5707963267948966e0
 RHS absp_2_69 1.5707963267948966e0
 RHS absm_2_69 -1.5707963267948966e0
 RHS absp_2_70 1.5707963267948966e0
 RHS absm_2_70 -1.5707963267948966e0
 RHS absp_2_71 1.5707963267948966e0
 RHS absm_2_71 -1.5707963267948966e0
 RHS absp_2_72 1.5707963267948966e0
 RHS absm_2_72 -1.5707963267948966e0
 RHS absp_2_73 1.5707963267948966e0
 RHS absm_2_73 -1.5707963267948966e0
 RHS absp_2_74 1.5707963267948966e0
 RHS absm_2_74 -1.5707963267948966e0
 RHS absp_2_75 1.5707963267948966e0
 RHS absm_2_75 -1.5707963267948966e0
 RHS absp_2_76 1.5707963267948966e0
 RHS absm_2_76 -1.5707963267948966e0
 RHS absp_2_77 1.5707963267948966e0
 RHS absm_2_77 -1.5707963267948966e0
 RHS absp_2_78 1.5707963267948966e0
 RHS absm_2_78 -1.5707963267948966e0
 RHS absp_2_79 1.5707963267948966e0
 RHS absm_2_79 -1.5707963267948966e0
 RHS absp_2_80 1.5707963267948966e0
 RHS absm_2_80 -1.5707963267948966e0
 RHS absp_2_81 1.5707963267948966e0
 RHS absm_2_81 -1.5707963267948966e0
 RHS absp_2_82 1.5707963267948966e0
 RHS absm_2_82 -1.5707963267948966e0
 RHS absp_2_83 1.5707963267948966e0
 RHS absm_2_83 -1.5707963267948966e0
 RHS absp_2_84 1.5707963267948966e0
 RHS absm_2_84 -1.5707963267948966e0
 RHS absp_2_85 1.5707963267948966e0
 RHS absm_2_85 -1.5707963267948966e0
 RHS absp_2_86 1.5707963267948966e0
 RHS absm_2_86 -1.5707963267948966e0
 RHS absp_2_87 1.5707963267948966e0
 RHS absm_2_87 -1.5707963267948966e0
 RHS absp_2_88 1.5707963267948966e0
 RHS absm_2_88 -1.5707963267948966e0
 RHS absp_2_89 1.5707963267948966e0
 RHS absm_2_89 -1.5707963267948966e0
 RHS absp_2_90 1.5707963267948966e0
 RHS absm_2_90 -1.5707963267948966e0
 RHS absp_2_91 1.5707963267948966e0
 RHS absm_2_91 -1.5707963267948966e0
 RHS absp_2_92 1.5707963267948966e0
 RHS absm_2_92 -1.5707963267948966e0
 RHS absp_2_93 1.5707963267948966e0
 RHS absm_2_93 -1.5707963267948966e0
 RHS absp_2_94 1.5707963267948966e0
 RHS absm_2_94 -1.5707963267948966e0
 RHS absp_2_95 1.5707963267948966e0
 RHS absm_2_95 -1.5707963267948966e0
 RHS absp_2_96 1.5707963267948966e0
 RHS absm_2_96 -1.5707963267948966e0
 RHS absp_2_97 1.5707963267948966e0
 RHS absm_2_97 -1.5707963267948966e0
 RHS absp_2_98 1.5707963267948966e0
 RHS absm_2_98 -1.5707963267948966e0
 RHS absp_2_99 1.5707963267948966e0
 RHS absm_2_99 -1.5707963267948966e0
 RHS absp_2_100 1.5707963267948966e0
 RHS absm_2_100 -1.5707963267948966e0
 RHS absp_2_101 1.5707963267948966e0
 RHS absm_2_101 -1.5707963267948966e0
 RHS absp_2_102 1.5707963267948966e0
 RHS absm_2_102 -1.5707963267948966e0
 RHS absp_2_103 1.5707963267948966e0
 RHS absm_2_103 -1.5707963267948966e0
 RHS absp_2_104 1.5707963267948966e0
 RHS absm_2_104 -1.5707963267948966e0
 RHS absp_2_105 1.5707963267948966e0
 RHS absm_2_105 -1.5707963267948966e0
 RHS absp_2_106 1.5707963267948966e0
 RHS absm_2_106 -1.5707963267948966e0
 RHS absp_2_107 1.5707963267948966e0
 RHS absm_2_107 -1.5707963267948966e0
 RHS absp_2_108 1.5707963267948966e0
 RHS absm_2_108 -1.5707963267948966e0
 RHS absp_2_109 1.5707963267948966e0
 RHS absm_2_109 -1.5707963267948966e0
 RHS absp_2_110 1.5707963267948966e0
 RHS absm_2_110 -1.5707963267948966e0
 RHS absp_2_111 1.5707963267948966e0
 RHS absm_2_111 -1.5707963267948966e0
 RHS absp_2_112 1.5707963267948966e0
 RHS absm_2_112 -1.5707963267948966e0
 RHS absp_2_113 1.5707963267948966e0
 RHS absm_2_113 -1.5707963267948966e0
 RHS absp_2_114 1.5707963267948966e0
 RHS absm_2_114 -1.5707963267948966e0
 RHS absp_2_115 1.5707963267948966e0
 RHS absm_2_115 -1.5707963267948966e0
 RHS absp_2_116 1.5707963267948966e0
 RHS absm_2_116 -1.5707963267948966e0
 RHS absp_2_117 1.5707963267948966e0
 RHS absm_2_117 -1.5707963267948966e0
 RHS absp_2_118 1.5707963267948966e0
 RHS absm_2_118 -1.5707963267948966e0
 RHS absp_2_119 1.5707963267948966e0
 RHS absm_2_119 -1.5707963267948966e0
 RHS absp_2_120 1.5707963267948966e0
 RHS absm_2_120 -1.5707963267948966e0
 RHS absp_2_121 1.5707963267948966e0
 RHS absm_2_121 -1.5707963267948966e0
 RHS absp_2_122 1.5707963267948966e0
 RHS absm_2_122 -1.5707963267948966e0
 RHS absp_2_123 1.5707963267948966e0
 RHS absm_2_123 -1.5707963267948966e0
 RHS absp_2_124 1.5707963267948966e0
 RHS absm_2_124 -1.5707963267948966e0
 RHS absp_2_125 1.5707963267948966e0
 RHS absm_2_125 -1.5707963267948966e0
 RHS absp_2_126 1.5707963267948966e0
 RHS absm_2_126 -1.5707963267948966e0
 RHS absp_2_127 1.5707963267948966e0
 RHS absm_2_127 -1.5707963267948966e0
 RHS absp_2_128 1.5707963267948966e0
 RHS absm_2_128 -1.5707963267948966e0
 RHS absp_2_129 1.5707963267948966e0
 RHS absm_2_129 -1.5707963267948966e0
 RHS absp_2_130 1.5707963267948966e0
 RHS absm_2_130 -1.5707963267948966e0
 RHS absp_2_131 1.5707963267948966e0
 RHS absm_2_131 -1.5707963267948966e0
 RHS absp_2_132 1.5707963267948966e0
 RHS absm_2_132 -1.5707963267948966e0
 RHS absp_2_133 1.5707963267948966e0
 RHS absm_2_133 -1.5707963267948966e0
 RHS absp_2_134 1.5707963267948966e0
 RHS absm_2_134 -1.5707963267948966e0
 RHS absp_2_135 1.5707963267948966e0
 RHS absm_2_135 -1.5707963267948966e0
 RHS absp_2_136 1.5707963267948966e0
 RHS absm_2_136 -1.5707963267948966e0
 RHS absp_2_137 1.5707963267948966e0
 RHS absm_2_137 -1.5707963267948966e0
 RHS absp_2_138 1.5707963267948966e0
 RHS absm_2_138 -1.5707963267948966e0
 RHS absp_2_139 1.5707963267948966e0
 RHS absm_2_139 -1.5707963267948966e0
 RHS absp_2_140 1.5707963267948966e0
 RHS absm_2_140 -1.5707963267948966e0
 RHS absp_2_141 1.5707963267948966e0
 RHS absm_2_141 -1.5707963267948966e0
 RHS absp_2_142 1.5707963267948966e0
 RHS absm_2_142 -1.5707963267948966e0
 RHS absp_2_143 1.5707963267948966e0
 RHS absm_2_143 -1.5707963267948966e0
 RHS absp_2_144 1.5707963267948966e0
 RHS absm_2_144 -1.5707963267948966e0
 RHS absp_2_145 1.5707963267948966e0
 RHS absm_2_145 -1.5707963267948966e0
 RHS absp_2_146 1.5707963267948966e0
 RHS absm_2_146 -1.5707963267948966e0
 RHS absp_2_147 1.5707963267948966e0
 RHS absm_2_147 -1.5707963267948966e0
 RHS absp_2_148 1.5707963267948966e0
 RHS absm_2_148 -1.5707963267948966e0
 RHS absp_2_149 1.5707963267948966e0
 RHS absm_2_149 -1.5707963267948966e0
 RHS absp_2_150 1.5707963267948966e0
 RHS absm_2_150 -1.5707963267948966e0
 RHS absp_2_151 1.5707963267948966e0
 RHS absm_2_151 -1.5707963267948966e0
 RHS absp_2_152 1.5707963267948966e0
 RHS absm_2_152 -1.5707963267948966e0
 RHS absp_2_153 1.5707963267948966e0
 RHS absm_2_153 -1.5707963267948966e0
 RHS absp_2_154 1.5707963267948966e0
 RHS absm_2_154 -1.5707963267948966e0
 RHS absp_2_155 1.5707963267948966e0
 RHS absm_2_155 -1.5707963267948966e0
 RHS absp_2_156 1.5707963267948966e0
 RHS absm_2_156 -1.5707963267948966e0
 RHS absp_2_157 1.5707963267948966e0
 RHS absm_2_157 -1.5707963267948966e0
 RHS absp_2_158 1.5707963267948966e0
 RHS absm_2_158 -1.5707963267948966e0
 RHS absp_2_159 1.5707963267948966e0
 RHS absm_2_159 -1.5707963267948966e0
 RHS absp_2_160 1.5707963267948966e0
 RHS absm_2_160 -1.5707963267948966e0
 RHS absp_2_161 1.5707963267948966e0
 RHS absm_2_161 -1.5707963267948966e0
 RHS absp_2_162 1.5707963267948966e0
 RHS absm_2_162 -1.5707963267948966e0
 RHS absp_2_163 1.5707963267948966e0
 RHS absm_2_163 -1.5707963267948966e0
 RHS absp_2_164 1.5707963267948966e0
 RHS absm_2_164 -1.5707963267948966e0
 RHS absp_2_165 1.5707963267948966e0
 RHS absm_2_165 -1.5707963267948966e0
 RHS absp_2_166 1.5707963267948966e0
 RHS absm_2_166 -1.5707963267948966e0
 RHS absp_2_167 1.5707963267948966e0
 RHS absm_2_167 -1.5707963267948966e0
 RHS absp_2_168 1.5707963267948966e0
 RHS absm_2_168 -1.5707963267948966e0
 RHS absp_2_169 1.5707963267948966e0
 RHS absm_2_169 -1.5707963267948966e0
 RHS absp_2_170 1.5707963267948966e0
 RHS absm_2_170 -1.5707963267948966e0
 RHS absp_2_171 1.5707963267948966e0
 RHS absm_2_171 -1.5707963267948966e0
 RHS absp_2_172 1.5707963267948966e0
 RHS absm_2_172 -1.5707963267948966e0
 RHS absp_2_173 1.5707963267948966e0
 RHS absm_2_173 -1.5707963267948966e0
 RHS absp_2_174 1.5707963267948966e0
 RHS absm_2_174 -1.5707963267948966e0
 RHS absp_2_175 1.5707963267948966e0
 RHS absm_2_175 -1.5707963267948966e0
 RHS absp_2_176 1.5707963267948966e0
 RHS absm_2_176 -1.5707963267948966e0
 RHS absp_2_177 1.5707963267948966e0
 RHS absm_2_177 -1.5707963267948966e0
 RHS absp_2_178 1.5707963267948966e0
 RHS absm_2_178 -1.5707963267948966e0
 RHS absp_2_179 1.5707963267948966e0
 RHS absm_2_179 -1.5707963267948966e0
 RHS absp_2_180 1.5707963267948966e0
 RHS absm_2_180 -1.5707963267948966e0
 RHS absp_2_181 1.5707963267948966e0
 RHS absm_2_181 -1.5707963267948966e0
 RHS absp_2_182 1.5707963267948966e0
 RHS absm_2_182 -1.5707963267948966e0
 RHS absp_2_183 1.5707963267948966e0
 RHS absm_2_183 -1.5707963267948966e0
 RHS absp_2_184 1.5707963267948966e0
 RHS absm_2_184 -1.5707963267948966e0
 RHS absp_2_185 1.5707963267948966e0
 RHS absm_2_185 -1.5707963267948966e0
 RHS absp_2_186 1.5707963267948966e0
 RHS absm_2_186 -1.5707963267948966e0
 RHS absp_2_187 1.5707963267948966e0
 RHS absm_2_187 -1.5707963267948966e0
 RHS absp_2_188 1.5707963267948966e0
 RHS absm_2_188 -1.5707963267948966e0
 RHS absp_2_189 1.5707963267948966e0
 RHS absm_2_189 -1.5707963267948966e0
 RHS absp_2_190 1.5707963267948966e0
 RHS absm_2_190 -1.5707963267948966e0
 RHS absp_2_191 1.5707963267948966e0
 RHS absm_2_191 -1.5707963267948966e0
 RHS absp_2_192 1.5707963267948966e0
 RHS absm_2_192 -1.5707963267948966e0
 RHS absp_2_193 1.5707963267948966e0
 RHS absm_2_193 -1.5707963267948966e0
 RHS absp_2_194 1.5707963267948966e0
 RHS absm_2_194 -1.5707963267948966e0
 RHS absp_2_195 1.5707963267948966e0
 RHS absm_2_195 -1.5707963267948966e0
 RHS absp_2_196 1.5707963267948966e0
 RHS absm_2_196 -1.5707963267948966e0
 RHS absp_2_197 1.5707963267948966e0
 RHS absm_2_197 -1.5707963267948966e0
 RHS absp_2_198 1.5707963267948966e0
 RHS absm_2_198 -1.5707963267948966e0
 RHS absp_2_199 1.5707963267948966e0
 RHS absm_2_199 -1.5707963267948966e0
 RHS absp_2_200 1.5707963267948966e0
 RHS absm_2_200 -1.5707963267948966e0
 RHS absp_2_201 1.5707963267948966e0
 RHS absm_2_201 -1.5707963267948966e0
 RHS absp_2_202 1.5707963267948966e0
 RHS absm_2_202 -1.5707963267948966e0
 RHS absp_2_203 1.5707963267948966e0
 RHS absm_2_203 -1.5707963267948966e0
 RHS absp_2_204 1.5707963267948966e0
 RHS absm_2_204 -1.5707963267948966e0
 RHS absp_2_205 1.5707963267948966e0
 RHS absm_2_205 -1.5707963267948966e0
 RHS absp_2_206 1.5707963267948966e0
 RHS absm_2_206 -1.5707963267948966e0
 RHS absp_2_207 1.5707963267948966e0
 RHS absm_2_207 -1.5707963267948966e0
 RHS absp_2_208 1.5707963267948966e0
 RHS absm_2_208 -1.5707963267948966e0
 RHS absp_2_209 1.5707963267948966e0
 RHS absm_2_209 -1.5707963267948966e0
 RHS absp_2_210 1.5707963267948966e0
 RHS absm_2_210 -1.5707963267948966e0
 RHS absp_2_211 1.5707963267948966e0
 RHS absm_2_211 -1.5707963267948966e0
 RHS absp_2_212 1.5707963267948966e0
 RHS absm_2_212 -1.5707963267948966e0
 RHS absp_2_213 1.5707963267948966e0
 RHS absm_2_213 -1.5707963267948966e0
 RHS absp_2_214 1.5707963267948966e0
 RHS absm_2_214 -1.5707963267948966e0
 RHS absp_2_215 1.5707963267948966e0
 RHS absm_2_215 -1.5707963267948966e0
 RHS absp_2_216 1.5707963267948966e0
 RHS absm_2_216 -1.5707963267948966e0
 RHS absp_2_217 1.5707963267948966e0
 RHS absm_2_217 -1.5707963267948966e0
 RHS absp_2_218 1.5707963267948966e0
 RHS absm_2_218 -1.5707963267948966e0
 RHS absp_2_219 1.5707963267948966e0
 RHS absm_2_219 -1.5707963267948966e0
 RHS absp_2_220 1.5707963267948966e0
 RHS absm_2_220 -1.5707963267948966e0
 RHS absp_2_221 1.5707963267948966e0
 RHS absm_2_221 -1.5707963267948966e0
 RHS absp_2_222 1.5707963267948966e0
 RHS absm_2_222 -1.5707963267948966e0
 RHS absp_2_223 1.5707963267948966e0
 RHS absm_2_223 -1.5707963267948966e0
 RHS absp_2_224 1.5707963267948966e0
 RHS absm_2_224 -1.5707963267948966e0
 RHS absp_2_225 1.5707963267948966e0
 RHS absm_2_225 -1.5707963267948966e0
 RHS absp_2_226 1.5707963267948966e0
 RHS absm_2_226 -1.5707963267948966e0
 RHS absp_2_227 1.5707963267948966e0
 RHS absm_2_227 -1.5707963267948966e0
 RHS absp_2_228 1.5707963267948966e0
 RHS absm_2_228 -1.5707963267948966e0
 RHS absp_2_229 1.5707963267948966e0
 RHS absm_2_229 -1.5707963267948966e0
 RHS absp_2_230 1.5707963267948966e0
 RHS absm_2_230 -1.5707963267948966e0
 RHS absp_2_231 1.5707963267948966e0
 RHS absm_2_231 -1.5707963267948966e0
 RHS absp_2_232 1.5707963267948966e0
 RHS absm_2_232 -1.5707963267948966e0
 RHS absp_2_233 1.5707963267948966e0
 RHS absm_2_233 -1.5707963267948966e0
 RHS absp_2_234 1.5707963267948966e0
 RHS absm_2_234 -1.5707963267948966e0
 RHS absp_2_235 1.5707963267948966e0
 RHS absm_2_235 -1.5707963267948966e0
 RHS absp_2_236 1.5707963267948966e0
 RHS absm_2_236 -1.5707963267948966e0
 RHS absp_2_237 1.5707963267948966e0
 RHS absm_2_237 -1.5707963267948966e0
 RHS absp_2_238 1.5707963267948966e0
 RHS absm_2_238 -1.5707963267948966e0
 RHS absp_2_239 1.5707963267948966e0
 RHS absm_2_239 -1.5707963267948966e0
 RHS absp_2_240 1.5707963267948966e0
 RHS absm_2_240 -1.5707963267948966e0
 RHS absp_2_241 1.5707963267948966e0
 RHS absm_2_241 -1.5707963267948966e0
 RHS absp_2_242 1.5707963267948966e0
 RHS absm_2_242 -1.5707963267948966e0
 RHS absp_2_243 1.5707963267948966e0
 RHS absm_2_243 -1.5707963267948966e0
 RHS absp_2_244 1.5707963267948966e0
 RHS absm_2_244 -1.5707963267948966e0
 RHS absp_2_245 1.5707963267948966e0
 RHS absm_2_245 -1.5707963267948966e0
 RHS absp_2_246 1.5707963267948966e0
 RHS absm_2_246 -1.5707963267948966e0
 RHS absp_2_247 1.5707963267948966e0
 RHS absm_2_247 -1.5707963267948966e0
 RHS absp_2_248 1.5707963267948966e0
 RHS absm_2_248 -1.5707963267948966e0
 RHS absp_2_249 1.5707963267948966e0
 RHS absm_2_249 -1.5707963267948966e0
 RHS absp_2_250 1.5707963267948966e0
 RHS absm_2_250 -1.5707963267948966e0
 RHS absp_2_251 1.5707963267948966e0
 RHS absm_2_251 -1.5707963267948966e0
 RHS absp_2_252 1.5707963267948966e0
 RHS absm_2_252 -1.5707963267948966e0
 RHS absp_2_253 1.5707963267948966e0
 RHS absm_2_253 -1.5707963267948966e0
 RHS absp_2_254 1.5707963267948966e0
 RHS absm_2_254 -1.5707963267948966e0
 RHS absp_2_255 1.5707963267948966e0
 RHS absm_2_255 -1.5707963267948966e0
 RHS absp_2_256 1.5707963267948966e0
 RHS absm_2_256 -1.5707963267948966e0
 RHS absp_2_257 1.5707963267948966e0
 RHS absm_2_257 -1.5707963267948966e0
 RHS absp_2_258 1.5707963267948966e0
 RHS absm_2_258 -1.5707963267948966e0
 RHS absp_2_259 1.5707963267948966e0
 RHS absm_2_259 -1.5707963267948966e0
 RHS absp_2_260 1.5707963267948966e0
 RHS absm_2_260 -1.5707963267948966e0
 RHS absp_2_261 1.5707963267948966e0
 RHS absm_2_261 -1.5707963267948966e0
 RHS absp_2_262 1.5707963267948966e0
 RHS absm_2_262 -1.5707963267948966e0
 RHS absp_2_263 1.5707963267948966e0
 RHS absm_2_263 -1.5707963267948966e0
 RHS absp_2_264 1.5707963267948966e0
 RHS absm_2_264 -1.5707963267948966e0
 RHS absp_2_265 1.5707963267948966e0
 RHS absm_2_265 -1.5707963267948966e0
 RHS absp_2_266 1.5707963267948966e0
 RHS absm_2_266 -1.5707963267948966e0
 RHS absp_2_267 1.5707963267948966e0
 RHS absm_2_267 -1.5707963267948966e0
 RHS absp_2_268 1.5707963267948966e0
 RHS absm_2_268 -1.5707963267948966e0
 RHS absp_2_269 1.5707963267948966e0
 RHS absm_2_269 -1.5707963267948966e0
 RHS absp_2_270 1.5707963267948966e0
 RHS absm_2_270 -1.5707963267948966e0
 RHS absp_2_271 1.5707963267948966e0
 RHS absm_2_271 -1.5707963267948966e0
 RHS absp_2_272 1.5707963267948966e0
 RHS absm_2_272 -1.5707963267948966e0
 RHS absp_2_273 1.5707963267948966e0
 RHS absm_2_273 -1.5707963267948966e0
 RHS absp_2_274 1.5707963267948966e0
 RHS absm_2_274 -1.5707963267948966e0
 RHS absp_2_275 1.5707963267948966e0
 RHS absm_2_275 -1.5707963267948966e0
 RHS absp_2_276 1.5707963267948966e0
 RHS absm_2_276 -1.5707963267948966e0
 RHS absp_2_277 1.5707963267948966e0
 RHS absm_2_277 -1.5707963267948966e0
 RHS absp_2_278 1.5707963267948966e0
 RHS absm_2_278 -1.5707963267948966e0
 RHS absp_2_279 1.5707963267948966e0
 RHS absm_2_279 -1.5707963267948966e0
 RHS absp_2_280 1.5707963267948966e0
 RHS absm_2_280 -1.5707963267948966e0
 RHS absp_2_281 1.5707963267948966e0
 RHS absm_2_281 -1.5707963267948966e0
 RHS absp_2_282 1.5707963267948966e0
 RHS absm_2_282 -1.5707963267948966e0
 RHS absp_2_283 1.5707963267948966e0
 RHS absm_2_283 -1.5707963267948966e0
 RHS absp_2_284 1.5707963267948966e0
 RHS absm_2_284 -1.5707963267948966e0
 RHS absp_2_285 1.5707963267948966e0
 RHS absm_2_285 -1.5707963267948966e0
 RHS absp_2_286 1.5707963267948966e0
 RHS absm_2_286 -1.5707963267948966e0
 RHS absp_2_287 1.5707963267948966e0
 RHS absm_2_287 -1.5707963267948966e0
 RHS absp_2_288 1.5707963267948966e0
 RHS absm_2_288 -1.5707963267948966e0
 RHS absp_2_289 1.5707963267948966e0
 RHS absm_2_289 -1.5707963267948966e0
 RHS absp_2_290 1.5707963267948966e0
 RHS absm_2_290 -1.5707963267948966e0
 RHS absp_2_291 1.5707963267948966e0
 RHS absm_2_291 -1.5707963267948966e0
 RHS absp_2_292 1.5707963267948966e0
 RHS absm_2_292 -1.5707963267948966e0
 RHS absp_2_293 1.5707963267948966e0
 RHS absm_2_293 -1.5707963267948966e0
 RHS absp_2_294 1.5707963267948966e0
 RHS absm_2_294 -1.5707963267948966e0
 RHS absp_2_295 1.5707963267948966e0
 RHS absm_2_295 -1.5707963267948966e0
 RHS absp_2_296 1.5707963267948966e0
 RHS absm_2_296 -1.5707963267948966e0
 RHS absp_2_297 1.5707963267948966e0
 RHS absm_2_297 -1.5707963267948966e0
 RHS absp_2_298 1.5707963267948966e0
 RHS absm_2_298 -1.5707963267948966e0
 RHS absp_2_299 1.5707963267948966e0
 RHS absm_2_299 -1.5707963267948966e0
 RHS absp_2_300 1.5707963267948966e0
 RHS absm_2_300 -1.5707963267948966e0
 RHS absp_2_301 1.5707963267948966e0
 RHS absm_2_301 -1.5707963267948966e0
 RHS absp_2_302 1.5707963267948966e0
 RHS absm_2_302 -1.5707963267948966e0
 RHS absp_2_303 1.5707963267948966e0
 RHS absm_2_303 -1.5707963267948966e0
 RHS absp_2_304 1.5707963267948966e0
 RHS absm_2_304 -1.5707963267948966e0
 RHS absp_2_305 1.5707963267948966e0
 RHS absm_2_305 -1.5707963267948966e0
 RHS absp_2_306 1.5707963267948966e0
 RHS absm_2_306 -1.5707963267948966e0
 RHS absp_2_307 1.5707963267948966e0
 RHS absm_2_307 -1.5707963267948966e0
 RHS absp_2_308 1.5707963267948966e0
 RHS absm_2_308 -1.5707963267948966e0
 RHS absp_2_309 1.5707963267948966e0
 RHS absm_2_309 -1.5707963267948966e0
 RHS absp_2_310 1.5707963267948966e0
 RHS absm_2_310 -1.5707963267948966e0
 RHS absp_2_311 1.5707963267948966e0
 RHS absm_2_311 -1.5707963267948966e0
 RHS absp_2_312 1.5707963267948966e0
 RHS absm_2_312 -1.5707963267948966e0
 RHS absp_2_313 1.5707963267948966e0
 RHS absm_2_313 -1.5707963267948966e0
 RHS absp_2_314 1.5707963267948966e0
 RHS absm_2_314 -1.5707963267948966e0
 RHS absp_2_315 1.5707963267948966e0
 RHS absm_2_315 -1.5707963267948966e0
 RHS absp_2_316 1.5707963267948966e0
 RHS absm_2_316 -1.5707963267948966e0
 RHS absp_2_317 1.5707963267948966e0
 RHS absm_2_317 -1.5707963267948966e0
 RHS absp_2_318 1.5707963267948966e0
 RHS absm_2_318 -1.5707963267948966e0
 RHS absp_2_319 1.5707963267948966e0
 RHS absm_2_319 -1.5707963267948966e0
 RHS absp_2_320 1.5707963267948966e0
 RHS absm_2_320 -1.5707963267948966e0
 RHS absp_2_321 1.5707963267948966e0
 RHS absm_2_321 -1.5707963267948966e0
 RHS absp_2_322 1.5707963267948966e0
 RHS absm_2_322 -1.5707963267948966e0
 RHS absp_2_323 1.5707963267948966e0
 RHS absm_2_323 -1.5707963267948966e0
 RHS absp_2_324 1.5707963267948966e0
 RHS absm_2_324 -1.5707963267948966e0
 RHS absp_2_325 1.5707963267948966e0
 RHS absm_2_325 -1.5707963267948966e0
 RHS absp_2_326 1.5707963267948966e0
 RHS absm_2_326 -1.5707963267948966e0
 RHS absp_2_327 1.5707963267948966e0
 RHS absm_2_327 -1.5707963267948966e0
 RHS absp_2_328 1.5707963267948966e0
 RHS absm_2_328 -1.5707963267948966e0
 RHS absp_2_329 1.5707963267948966e0
 RHS absm_2_329 -1.5707963267948966e0
 RHS absp_2_330 1.5707963267948966e0
 RHS absm_2_330 -1.5707963267948966e0
 RHS absp_2_331 1.5707963267948966e0
 RHS absm_2_331 -1.5707963267948966e0
 RHS absp_2_332 1.5707963267948966e0
 RHS absm_2_332 -1.5707963267948966e0
 RHS absp_2_333 1.5707963267948966e0
 RHS absm_2_333 -1.5707963267948966e0
 RHS absp_2_334 1.5707963267948966e0
 RHS absm_2_334 -1.5707963267948966e0
 RHS absp_2_335 1.5707963267948966e0
 RHS absm_2_335 -1.5707963267948966e0
 RHS absp_2_336 1.5707963267948966e0
 RHS absm_2_336 -1.5707963267948966e0
 RHS absp_2_337 1.5707963267948966e0
 RHS absm_2_337 -1.5707963267948966e0
 RHS absp_2_338 1.5707963267948966e0
 RHS absm_2_338 -1.5707963267948966e0
 RHS absp_2_339 1.5707963267948966e0
 RHS absm_2_339 -1.5707963267948966e0
 RHS absp_2_340 1.5707963267948966e0
 RHS absm_2_340 -1.5707963267948966e0
 RHS absp_2_341 1.5707963267948966e0
 RHS absm_2_341 -1.5707963267948966e0
 RHS absp_2_342 1.5707963267948966e0
 RHS absm_2_342 -1.5707963267948966e0
 RHS absp_2_343 1.5707963267948966e0
 RHS absm_2_343 -1.5707963267948966e0
 RHS absp_2_344 1.5707963267948966e0
 RHS absm_2_344 -1.5707963267948966e0
 RHS absp_2_345 1.5707963267948966e0
 RHS absm_2_345 -1.5707963267948966e0
 RHS absp_2_346 1.5707963267948966e0
 RHS absm_2_346 -1.5707963267948966e0
 RHS absp_2_347 1.5707963267948966e0
 RHS absm_2_347 -1.5707963267948966e0
 RHS absp_2_348 1.5707963267948966e0
 RHS absm_2_348 -1.5707963267948966e0
 RHS absp_2_349 1.5707963267948966e0
 RHS absm_2_349 -1.5707963267948966e0
 RHS absp_2_350 1.5707963267948966e0
 RHS absm_2_350 -1.5707963267948966e0
 RHS absp_2_351 1.5707963267948966e0
 RHS absm_2_351 -1.5707963267948966e0
 RHS absp_2_352 1.5707963267948966e0
 RHS absm_2_352 -1.5707963267948966e0
 RHS absp_2_353 1.5707963267948966e0
 RHS absm_2_353 -1.5707963267948966e0
 RHS absp_2_354 1.5707963267948966e0
 RHS absm_2_354 -1.5707963267948966e0
 RHS absp_2_355 1.5707963267948966e0
 RHS absm_2_355 -1.5707963267948966e0
 RHS absp_2_356 1.5707963267948966e0
 RHS absm_2_356 -1.5707963267948966e0
 RHS absp_2_357 1.5707963267948966e0
 RHS absm_2_357 -1.5707963267948966e0
 RHS absp_2_358 1.5707963267948966e0
 RHS absm_2_358 -1.5707963267948966e0
 RHS absp_2_359 1.5707963267948966e0
 RHS absm_2_359 -1.5707963267948966e0
 RHS absp_2_360 1.5707963267948966e0
 RHS absm_2_360 -1.5707963267948966e0
 RHS absp_2_361 1.5707963267948966e0
 RHS absm_2_361 -1.5707963267948966e0
 RHS absp_2_362 1.5707963267948966e0
 RHS absm_2_362 -1.5707963267948966e0
 RHS absp_2_363 1.5707963267948966e0
 RHS absm_2_363 -1.5707963267948966e0
 RHS absp_2_364 1.5707963267948966e0
 RHS absm_2_364 -1.5707963267948966e0
 RHS absp_2_365 1.5707963267948966e0
 RHS absm_2_365 -1.5707963267948966e0
 RHS absp_2_366 1.5707963267948966e0
 RHS absm_2_366 -1.5707963267948966e0
 RHS absp_2_367 1.5707963267948966e0
 RHS absm_2_367 -1.5707963267948966e0
 RHS absp_2_368 1.5707963267948966e0
 RHS absm_2_368 -1.5707963267948966e0
 RHS absp_2_369 1.5707963267948966e0
 RHS absm_2_369 -1.5707963267948966e0
 RHS absp_2_370 1.5707963267948966e0
 RHS absm_2_370 -1.5707963267948966e0
 RHS absp_2_371 1.5707963267948966e0
 RHS absm_2_371 -1.5707963267948966e0
 RHS absp_2_372 1.5707963267948966e0
 RHS absm_2_372 -1.5707963267948966e0
 RHS absp_2_373 1.5707963267948966e0
 RHS absm_2_373 -1.5707963267948966e0
 RHS absp_2_374 1.5707963267948966e0
 RHS absm_2_374 -1.5707963267948966e0
 RHS absp_2_375 1.5707963267948966e0
 RHS absm_2_375 -1.5707963267948966e0
 RHS absp_2_376 1.5707963267948966e0
 RHS absm_2_376 -1.5707963267948966e0
 RHS absp_2_377 1.5707963267948966e0
 RHS absm_2_377 -1.5707963267948966e0
 RHS absp_2_378 1.5707963267948966e0
 RHS absm_2_378 -1.5707963267948966e0
 RHS absp_2_379 1.5707963267948966e0
 RHS absm_2_379 -1.5707963267948966e0
 RHS absp_2_380 1.5707963267948966e0
 RHS absm_2_380 -1.5707963267948966e0
 RHS absp_2_381 1.5707963267948966e0
 RHS absm_2_381 -1.5707963267948966e0
 RHS absp_2_382 1.5707963267948966e0
 RHS absm_2_382 -1.5707963267948966e0
 RHS absp_2_383 1.5707963267948966e0
 RHS absm_2_383 -1.5707963267948966e0
 RHS absp_2_384 1.5707963267948966e0
 RHS absm_2_384 -1.5707963267948966e0
 RHS absp_2_385 1.5707963267948966e0
 RHS absm_2_385 -1.5707963267948966e0
 RHS absp_2_386 1.5707963267948966e0
 RHS absm_2_386 -1.5707963267948966e0
 RHS absp_2_387 1.5707963267948966e0
 RHS absm_2_387 -1.5707963267948966e0
 RHS absp_2_388 1.5707963267948966e0
 RHS absm_2_388 -1.5707963267948966e0
 RHS absp_2_389 1.5707963267948966e0
 RHS absm_2_389 -1.5707963267948966e0
 RHS absp_2_390 1.5707963267948966e0
 RHS absm_2_390 -1.5707963267948966e0
 RHS absp_2_391 1.5707963267948966e0
 RHS absm_2_391 -1.5707963267948966e0
 RHS absp_2_392 1.5707963267948966e0
 RHS absm_2_392 -1.5707963267948966e0
 RHS absp_2_393 1.5707963267948966e0
 RHS absm_2_393 -1.5707963267948966e0
 RHS absp_2_394 1.5707963267948966e0
 RHS absm_2_394 -1.5707963267948966e0
 RHS absp_2_395 1.5707963267948966e0
 RHS absm_2_395 -1.5707963267948966e0
 RHS absp_2_396 1.5707963267948966e0
 RHS absm_2_396 -1.5707963267948966e0
 RHS absp_2_397 1.5707963267948966e0
 RHS absm_2_397 -1.5707963267948966e0
 RHS absp_2_398 1.5707963267948966e0
 RHS absm_2_398 -1.5707963267948966e0
 RHS absp_2_399 1.5707963267948966e0
 RHS absm_2_399 -1.5707963267948966e0
 RHS absp_2_400 1.5707963267948966e0
 RHS absm_2_400 -1.5707963267948966e0
 RHS absp_2_401 1.5707963267948966e0
 RHS absm_2_401 -1.5707963267948966e0
 RHS absp_2_402 1.5707963267948966e0
 RHS absm_2_402 -1.5707963267948966e0
 RHS absp_2_403 1.5707963267948966e0
 RHS absm_2_403 -1.5707963267948966e0
 RHS absp_2_404 1.5707963267948966e0
 RHS absm_2_404 -1.5707963267948966e0
 RHS absp_2_405 1.5707963267948966e0
 RHS absm_2_405 -1.5707963267948966e0
 RHS absp_2_406 1.5707963267948966e0
 RHS absm_2_406 -1.5707963267948966e0
 RHS absp_2_407 1.5707963267948966e0
 RHS absm_2_407 -1.5707963267948966e0
 RHS absp_2_408 1.5707963267948966e0
 RHS absm_2_408 -1.5707963267948966e0
 RHS absp_2_409 1.5707963267948966e0
 RHS absm_2_409 -1.5707963267948966e0
 RHS absp_2_410 1.5707963267948966e0
 RHS absm_2_410 -1.5707963267948966e0
 RHS absp_2_411 1.5707963267948966e0
 RHS absm_2_411 -1.5707963267948966e0
 RHS absp_2_412 1.5707963267948966e0
 RHS absm_2_412 -1.5707963267948966e0
 RHS absp_2_413 1.5707963267948966e0
 RHS absm_2_413 -1.5707963267948966e0
 RHS absp_2_414 1.5707963267948966e0
 RHS absm_2_414 -1.5707963267948966e0
 RHS absp_2_415 1.5707963267948966e0
 RHS absm_2_415 -1.5707963267948966e0
 RHS absp_2_416 1.5707963267948966e0
 RHS absm_2_416 -1.5707963267948966e0
 RHS absp_2_417 1.5707963267948966e0
 RHS absm_2_417 -1.5707963267948966e0
 RHS absp_2_418 1.5707963267948966e0
 RHS absm_2_418 -1.5707963267948966e0
 RHS absp_2_419 1.5707963267948966e0
 RHS absm_2_419 -1.5707963267948966e0
 RHS absp_2_420 1.5707963267948966e0
 RHS absm_2_420 -1.5707963267948966e0
 RHS absp_2_421 1.5707963267948966e0
 RHS absm_2_421 -1.5707963267948966e0
 RHS absp_2_422 1.5707963267948966e0
 RHS absm_2_422 -1.5707963267948966e0
 RHS absp_2_423 1.5707963267948966e0
 RHS absm_2_423 -1.5707963267948966e0
 RHS absp_2_424 1.5707963267948966e0
 RHS absm_2_424 -1.5707963267948966e0
 RHS absp_2_425 1.5707963267948966e0
 RHS absm_2_425 -1.5707963267948966e0
 RHS absp_2_426 1.5707963267948966e0
 RHS absm_2_426 -1.5707963267948966e0
 RHS absp_2_427 1.5707963267948966e0
 RHS absm_2_427 -1.5707963267948966e0
 RHS absp_2_428 1.5707963267948966e0
 RHS absm_2_428 -1.5707963267948966e0
 RHS absp_2_429 1.5707963267948966e0
 RHS absm_2_429 -1.5707963267948966e0
 RHS absp_2_430 1.5707963267948966e0
 RHS absm_2_430 -1.5707963267948966e0
 RHS absp_2_431 1.5707963267948966e0
 RHS absm_2_431 -1.5707963267948966e0
 RHS absp_2_432 1.5707963267948966e0
 RHS absm_2_432 -1.5707963267948966e0
 RHS absp_2_433 1.5707963267948966e0
 RHS absm_2_433 -1.5707963267948966e0
 RHS absp_2_434 1.5707963267948966e0
 RHS absm_2_434 -1.5707963267948966e0
 RHS absp_2_435 1.5707963267948966e0
 RHS absm_2_435 -1.5707963267948966e0
 RHS absp_2_436 1.5707963267948966e0
 RHS absm_2_436 -1.5707963267948966e0
 RHS absp_2_437 1.5707963267948966e0
 RHS absm_2_437 -1.5707963267948966e0
 RHS absp_2_438 1.5707963267948966e0
 RHS absm_2_438 -1.5707963267948966e0
 RHS absp_2_439 1.5707963267948966e0
 RHS absm_2_439 -1.5707963267948966e0
 RHS absp_2_440 1.5707963267948966e0
 RHS absm_2_440 -1.5707963267948966e0
 RHS absp_2_441 1.5707963267948966e0
 RHS absm_2_441 -1.5707963267948966e0
 RHS absp_2_442 1.5707963267948966e0
 RHS absm_2_442 -1.5707963267948966e0
 RHS absp_2_443 1.5707963267948966e0
 RHS absm_2_443 -1.5707963267948966e0
 RHS absp_2_444 1.5707963267948966e0
 RHS absm_2_444 -1.5707963267948966e0
 RHS absp_2_445 1.5707963267948966e0
 RHS absm_2_445 -1.5707963267948966e0
 RHS absp_2_446 1.5707963267948966e0
 RHS absm_2_446 -1.5707963267948966e0
 RHS absp_2_447 1.5707963267948966e0
 RHS absm_2_447 -1.5707963267948966e0
 RHS absp_2_448 1.5707963267948966e0
 RHS absm_2_448 -1.5707963267948966e0
 RHS absp_2_449 1.5707963267948966e0
 RHS absm_2_449 -1.5707963267948966e0
 RHS absp_2_450 1.5707963267948966e0
 RHS absm_2_450 -1.5707963267948966e0
 RHS absp_2_451 1.5707963267948966e0
 RHS absm_2_451 -1.5707963267948966e0
 RHS absp_2_452 1.5707963267948966e0
 RHS absm_2_452 -1.5707963267948966e0
 RHS absp_2_453 1.5707963267948966e0
 RHS absm_2_453 -1.5707963267948966e0
 RHS absp_2_454 1.5707963267948966e0
 RHS absm_2_454 -1.5707963267948966e0
 RHS absp_2_455 1.5707963267948966e0
 RHS absm_2_455 -1.5707963267948966e0
 RHS absp_2_456 1.5707963267948966e0
 RHS absm_2_456 -1.5707963267948966e0
 RHS absp_2_457 1.5707963267948966e0
 RHS absm_2_457 -1.5707963267948966e0
 RHS absp_2_458 1.5707963267948966e0
 RHS absm_2_458 -1.5707963267948966e0
 RHS absp_2_459 1.5707963267948966e0
 RHS absm_2_459 -1.5707963267948966e0
 RHS absp_2_460 1.5707963267948966e0
 RHS absm_2_460 -1.5707963267948966e0
BOUNDS
 LO BND u_1_1 2e-1
 UP BND u_1_1 1e0
 LO BND u_1_2 2e-1
 UP BND u_1_2 1e0
 LO BND u_1_3 2e-1
 UP BND u_1_3 1e0
 LO BND u_1_4 2e-1
 UP BND u_1_4 1e0
 LO BND u_1_5 2e-1
 UP BND u_1_5 1e0
 LO BND u_1_6 2e-1
 UP BND u_1_6 1e0
 LO BND u_1_7 2e-1
 UP BND u_1_7 1e0
 LO BND u_1_8 2e-1
 UP BND u_1_8 1e0
 LO BND u_1_9 2e-1
 UP BND u_1_9 1e0
 LO BND u_1_10 2e-1
 UP BND u_1_10 1e0
 LO BND u_1_11 2e-1
 UP BND u_1_11 1e0
 LO BND u_1_12 2e-1
 UP BND u_1_12 1e0
 LO BND u_1_13 2e-1
 UP BND u_1_13 1e0
 LO BND u_1_14 2e-1
 UP BND u_1_14 1e0
 LO BND u_1_15 2e-1
 UP BND u_1_15 1e0
 LO BND u_1_16 2e-1
 UP BND u_1_16 1e0
 LO BND u_1_17 2e-1
 UP BND u_1_17 1e0
 LO BND u_1_18 2e-1
 UP BND u_1_18 1e0
 LO BND u_1_19 2e-1
 UP BND u_1_19 1e0
 LO BND u_1_20 2e-1
 UP BND u_1_20 1e0
 LO BND u_1_21 2e-1
 UP BND u_1_21 1e0
 LO BND u_1_22 2e-1
 UP BND u_1_22 1e0
 LO BND u_1_23 2e-1
 UP BND u_1_23 1e0
 LO BND u_1_24 2e-1
 UP BND u_1_24 1e0
 LO BND u_1_25 2e-1
 UP BND u_1_25 1e0
 LO BND u_1_26 2e-1
 UP BND u_1_26 1e0
 LO BND u_1_27 2e-1
 UP BND u_1_27 1e0
 LO BND u_1_28 2e-1
 UP BND u_1_28 1e0
 LO BND u_1_29 2e-1
 UP BND u_1_29 1e0
 LO BND u_1_30 2e-1
 UP BND u_1_30 1e0
 LO BND u_1_31 2e-1
 UP BND u_1_31 1e0
 LO BND u_1_32 2e-1
 UP BND u_1_32 1e0
 LO BND u_1_33 2e-1
 UP BND u_1_33 1e0
 LO BND u_1_34 2e-1
 UP BND u_1_34 1e0
 LO BND u_1_35 2e-1
 UP BND u_1_35 1e0
 LO BND u_1_36 2e-1
 UP BND u_1_36 1e0
 LO BND u_1_37 2e-1
 UP BND u_1_37 1e0
 LO BND u_1_38 2e-1
 UP BND u_1_38 1e0
 LO BND u_1_39 2e-1
 UP BND u_1_39 1e0
 LO BND u_1_40 2e-1
 UP BND u_1_40 1e0
 LO BND u_1_41 2e-1
 UP BND u_1_41 1e0
 LO BND u_1_42 2e-1
 UP BND u_1_42 1e0
 LO BND u_1_43 2e-1
 UP BND u_1_43 1e0
 LO BND u_1_44 2e-1
 UP BND u_1_44 1e0
 LO BND u_1_45 2e-1
 UP BND u_1_45 1e0
 LO BND u_1_46 2e-1
 UP BND u_1_46 1e0
 LO BND u_1_47 2e-1
 UP BND u_1_47 1e0
 LO BND u_1_48 2e-1
 UP BND u_1_48 1e0
 LO BND u_1_49 2e-1
 UP BND u_1_49 1e0
 LO BND u_1_50 2e-1
 UP BND u_1_50 1e0
 LO BND u_1_51 2e-1
 UP BND u_1_51 1e0
 LO BND u_1_52 2e-1
 UP BND u_1_52 1e0
 LO BND u_1_53 2e-1
 UP BND u_1_53 1e0
 LO BND u_1_54 2e-1
 UP BND u_1_54 1e0
 LO BND u_1_55 2e-1
 UP BND u_1_55 1e0
 LO BND u_1_56 2e-1
 UP BND u_1_56 1e0
 LO BND u_1_57 2e-1
 UP BND u_1_57 1e0
 LO BND u_1_58 2e-1
 UP BND u_1_58 1e0
 LO BND u_1_59 2e-1
 UP BND u_1_59 1e0
 LO BND u_1_60 2e-1
 UP BND u_1_60 1e0
 LO BND u_1_61 2e-1
 UP BND u_1_61 1e0
 LO BND u_1_62 2e-1
 UP BND u_1_62 1e0
 LO BND u_1_63 2e-1
 UP BND u_1_63 1e0
 LO BND u_1_64 2e-1
 UP BND u_1_64 1e0
 LO BND u_1_65 2e-1
 UP BND u_1_65 1e0
 LO BND u_1_66 2e-1
 UP BND u_1_66 1e0
 LO BND u_1_67 2e-1
 UP BND u_1_67 1e0
 LO BND u_1_68 2e-1
 UP BND u_1_68 1e0
 LO BND u_1_69 2e-1
 UP BND u_1_69 1e0
 LO BND u_1_70 2e-1
 UP BND u_1_70 1e0
 LO BND u_1_71 2e-1
 UP BND u_1_71 1e0
 LO BND u_1_72 2e-1
 UP BND u_1_72 1e0
 LO BND u_1_73 2e-1
 UP BND u_1_73 1e0
 LO BND u_1_74 2e-1
 UP BND u_1_74 1e0
 LO BND u_1_75 2e-1
 UP BND u_1_75 1e0
 LO BND u_1_76 2e-1
 UP BND u_1_76 1e0
 LO BND u_1_77 2e-1
 UP BND u_1_77 1e0
 LO BND u_1_78 2e-1
 UP BND u_1_78 1e0
 LO BND u_1_79 2e-1
 UP BND u_1_79 1e0
 LO BND u_1_80 2e-1
 UP BND u_1_80 1e0
 LO BND u_1_81 2e-1
 UP BND u_1_81 1e0
 LO BND u_1_82 2e-1
 UP BND u_1_82 1e0
 LO BND u_1_83 2e-1
 UP BND u_1_83 1e0
 LO BND u_1_84 2e-1
 UP BND u_1_84 1e0
 LO BND u_1_85 2e-1
 UP BND u_1_85 1e0
 LO BND u_1_86 2e-1
 UP BND u_1_86 1e0
 LO BND u_1_87 2e-1
 UP BND u_1_87 1e0
 LO BND u_1_88 2e-1
 UP BND u_1_88 1e0
 LO BND u_1_89 2e-1
 UP BND u_1_89 1e0
 LO BND u_1_90 2e-1
 UP BND u_1_90 1e0
 LO BND u_1_91 2e-1
 UP BND u_1_91 1e0
 LO BND u_1_92 2e-1
 UP BND u_1_92 1e0
 LO BND u_1_93 2e-1
 UP BND u_1_93 1e0
 LO BND u_1_94 2e-1
 UP BND u_1_94 1e0
 LO BND u_1_95 2e-1
 UP BND u_1_95 1e0
 LO BND u_1_96 2e-1
 UP BND u_1_96 1e0
 LO BND u_1_97 2e-1
 UP BND u_1_97 1e0
 LO BND u_1_98 2e-1
 UP BND u_1_98 1e0
 LO BND u_1_99 2e-1
 UP BND u_1_99 1e0
 LO BND u_1_100 2e-1
 UP BND u_1_100 1e0
 LO BND u_1_101 2e-1
 UP BND u_1_101 1e0
 LO BND u_1_102 2e-1
 UP BND u_1_102 1e0
 LO BND u_1_103 2e-1
 UP BND u_1_103 1e0
 LO BND u_1_104 2e-1
 UP BND u_1_104 1e0
 LO BND u_1_105 2e-1
 UP BND u_1_105 1e0
 LO BND u_1_106 2e-1
 UP BND u_1_106 1e0
 LO BND u_1_107 2e-1
 UP BND u_1_107 1e0
 LO BND u_1_108 2e-1
 UP BND u_1_108 1e0
 LO BND u_1_109 2e-1
 UP BND u_1_109 1e0
 LO BND u_1_110 2e-1
 UP BND u_1_110 1e0
 LO BND u_1_111 2e-1
 UP BND u_1_111 1e0
 LO BND u_1_112 2e-1
 UP BND u_1_112 1e0
 LO BND u_1_113 2e-1
 UP BND u_1_113 1e0
 LO BND u_1_114 2e-1
 UP BND u_1_114 1e0
 LO BND u_1_115 2e-1
 UP BND u_1_115 1e0
 LO BND u_1_116 2e-1
 UP BND u_1_116 1e0
 LO BND u_1_117 2e-1
 UP BND u_1_117 1e0
 LO BND u_1_118 2e-1
 UP BND u_1_118 1e0
 LO BND u_1_119 2e-1
 UP BND u_1_119 1e0
 LO BND u_1_120 2e-1
 UP BND u_1_120 1e0
 LO BND u_1_121 2e-1
 UP BND u_1_121 1e0
 LO BND u_1_122 2e-1
 UP BND u_1_122 1e0
 LO BND u_1_123 2e-1
 UP BND u_1_123 1e0
 LO BND u_1_124 2e-1
 UP BND u_1_124 1e0
 LO BND u_1_125 2e-1
 UP BND u_1_125 1e0
 LO BND u_1_126 2e-1
 UP BND u_1_126 1e0
 LO BND u_1_127 2e-1
 UP BND u_1_127 1e0
 LO BND u_1_128 2e-1
 UP BND u_1_128 1e0
 LO BND u_1_129 2e-1
 UP BND u_1_129 1e0
 LO BND u_1_130 2e-1
 UP BND u_1_130 1e0
 LO BND u_1_131 2e-1
 UP BND u_1_131 1e0
 LO BND u_1_132 2e-1
 UP BND u_1_132 1e0
 LO BND u_1_133 2e-1
 UP BND u_1_133 1e0
 LO BND u_1_134 2e-1
 UP BND u_1_134 1e0
 LO BND u_1_135 2e-1
 UP BND u_1_135 1e0
 LO BND u_1_136 2e-1
 UP BND u_1_136 1e0
 LO BND u_1_137 2e-1
 UP BND u_1_137 1e0
 LO BND u_1_138 2e-1
 UP BND u_1_138 1e0
 LO BND u_1_139 2e-1
 UP BND u_1_139 1e0
 LO BND u_1_140 2e-1
 UP BND u_1_140 1e0
 LO BND u_1_141 2e-1
 UP BND u_1_141 1e0
 LO BND u_1_142 2e-1
 UP BND u_1_142 1e0
 LO BND u_1_143 2e-1
 UP BND u_1_143 1e0
 LO BND u_1_144 2e-1
 UP BND u_1_144 1e0
 LO BND u_1_145 2e-1
 UP BND u_1_145 1e0
 LO BND u_1_146 2e-1
 UP BND u_1_146 1e0
 LO BND u_1_147 2e-1
 UP BND u_1_147 1e0
 LO BND u_1_148 2e-1
 UP BND u_1_148 1e0
 LO BND u_1_149 2e-1
 UP BND u_1_149 1e0
 LO BND u_1_150 2e-1
 UP BND u_1_150 1e0
 LO BND u_1_151 2e-1
 UP BND u_1_151 1e0
 LO BND u_1_152 2e-1
 UP BND u_1_152 1e0
 LO BND u_1_153 2e-1
 UP BND u_1_153 1e0
 LO BND u_1_154 2e-1
 UP BND u_1_154 1e0
 LO BND u_1_155 2e-1
 UP BND u_1_155 1e0
 LO BND u_1_156 2e-1
 UP BND u_1_156 1e0
 LO BND u_1_157 2e-1
 UP BND u_1_157 1e0
 LO BND u_1_158 2e-1
 UP BND u_1_158 1e0
 LO BND u_1_159 2e-1
 UP BND u_1_159 1e0
 LO BND u_1_160 2e-1
 UP BND u_1_160 1e0
 LO BND u_1_161 2e-1
 UP BND u_1_161 1e0
 LO BND u_1_162 2e-1
 UP BND u_1_162 1e0
 LO BND u_1_163 2e-1
 UP BND u_1_163 1e0
 LO BND u_1_164 2e-1
 UP BND u_1_164 1e0
 LO BND u_1_165 2e-1
 UP BND u_1_165 1e0
 LO BND u_1_166 2e-1
 UP BND u_1_166 1e0
 LO BND u_1_167 2e-1
 UP BND u_1_167 1e0
 LO BND u_1_168 2e-1
 UP BND u_1_168 1e0
 LO BND u_1_169 2e-1
 UP BND u_1_169 1e0
 LO BND u_1_170 2e-1
 UP BND u_1_170 1e0
 LO BND u_1_171 2e-1
 UP BND u_1_171 1e0
 LO BND u_1_172 2e-1
 UP BND u_1_172 1e0
 LO BND u_1_173 2e-1
 UP BND u_1_173 1e0
 LO BND u_1_174 2e-1
 UP BND u_1_174 1e0
 LO BND u_1_175 2e-1
 UP BND u_1_175 1e0
 LO BND u_1_176 2e-1
 UP BND u_1_176 1e0
 LO BND u_1_177 2e-1
 UP BND u_1_177 1e0
 LO BND u_1_178 2e-1
 UP BND u_1_178 1e0
 LO BND u_1_179 2e-1
 UP BND u_1_179 1e0
 LO BND u_1_180 2e-1
 UP BND u_1_180 1e0
 LO BND u_1_181 2e-1
 UP BND u_1_181 1e0
 LO BND u_1_182 2e-1
 UP BND u_1_182 1e0
 LO BND u_1_183 2e-1
 UP BND u_1_183 1e0
 LO BND u_1_184 2e-1
 UP BND u_1_184 1e0
 LO BND u_1_185 2e-1
 UP BND u_1_185 1e0
 LO BND u_1_186 2e-1
 UP BND u_1_186 1e0
 LO BND u_1_187 2e-1
 UP BND u_1_187 1e0
 LO BND u_1_188 2e-1
 UP BND u_1_188 1e0
 LO BND u_1_189 2e-1
 UP BND u_1_189 1e0
 LO BND u_1_190 2e-1
 UP BND u_1_190 1e0
 LO BND u_1_191 2e-1
 UP BND u_1_191 1e0
 LO BND u_1_192 2e-1
 UP BND u_1_192 1e0
 LO BND u_1_193 2e-1
 UP BND u_1_193 1e0
 LO BND u_1_194 2e-1
 UP BND u_1_194 1e0
 LO BND u_1_195 2e-1
 UP BND u_1_195 1e0
 LO BND u_1_196 2e-1
 UP BND u_1_196 1e0
 LO BND u_1_197 2e-1
 UP BND u_1_197 1e0
 LO BND u_1_198 2e-1
 UP BND u_1_198 1e0
 LO BND u_1_199 2e-1
 UP BND u_1_199 1e0
 LO BND u_1_200 2e-1
 UP BND u_1_200 1e0
 LO BND u_1_201 2e-1
 UP BND u_1_201 1e0
 LO BND u_1_202 2e-1
 UP BND u_1_202 1e0
 LO BND u_1_203 2e-1
 UP BND u_1_203 1e0
 LO BND u_1_204 2e-1
 UP BND u_1_204 1e0
 LO BND u_1_205 2e-1
 UP BND u_1_205 1e0
 LO BND u_1_206 2e-1
 UP BND u_1_206 1e0
 LO BND u_1_207 2e-1
 UP BND u_1_207 1e0
 LO BND u_1_208 2e-1
 UP BND u_1_208 1e0
 LO BND u_1_209 2e-1
 UP BND u_1_209 1e0
 LO BND u_1_210 2e-1
 UP BND u_1_210 1e0
 LO BND u_1_211 2e-1
 UP BND u_1_211 1e0
 LO BND u_1_212 2e-1
 UP BND u_1_212 1e0
 LO BND u_1_213 2e-1
 UP BND u_1_213 1e0
 LO BND u_1_214 2e-1
 UP BND u_1_214 1e0
 LO BND u_1_215 2e-1
 UP BND u_1_215 1e0
 LO BND u_1_216 2e-1
 UP BND u_1_216 1e0
 LO BND u_1_217 2e-1
 UP BND u_1_217 1e0
 LO BND u_1_218 2e-1
 UP BND u_1_218 1e0
 LO BND u_1_219 2e-1
 UP BND u_1_219 1e0
 LO BND u_1_220 2e-1
 UP BND u_1_220 1e0
 LO BND u_1_221 2e-1
 UP BND u_1_221 1e0
 LO BND u_1_222 2e-1
 UP BND u_1_222 1e0
 LO BND u_1_223 2e-1
 UP BND u_1_223 1e0
 LO BND u_1_224 2e-1
 UP BND u_1_224 1e0
 LO BND u_1_225 2e-1
 UP BND u_1_225 1e0
 LO BND u_1_226 2e-1
 UP BND u_1_226 1e0
 LO BND u_1_227 2e-1
 UP BND u_1_227 1e0
 LO BND u_1_228 2e-1
 UP BND u_1_228 1e0
 LO BND u_1_229 2e-1
 UP BND u_1_229 1e0
 LO BND u_1_230 2e-1
 UP BND u_1_230 1e0
 LO BND u_1_231 2e-1
 UP BND u_1_231 1e0
 LO BND u_1_232 2e-1
 UP BND u_1_232 1e0
 LO BND u_1_233 2e-1
 UP BND u_1_233 1e0
 LO BND u_1_234 2e-1
 UP BND u_1_234 1e0
 LO BND u_1_235 2e-1
 UP BND u_1_235 1e0
 LO BND u_1_236 2e-1
 UP BND u_1_236 1e0
 LO BND u_1_237 2e-1
 UP BND u_1_237 1e0
 LO BND u_1_238 2e-1
 UP BND u_1_238 1e0
 LO BND u_1_239 2e-1
 UP BND u_1_239 1e0
 LO BND u_1_240 2e-1
 UP BND u_1_240 1e0
 LO BND u_1_241 2e-1
 UP BND u_1_241 1e0
 LO BND u_1_242 2e-1
 UP BND u_1_242 1e0
 LO BND u_1_243 2e-1
 UP BND u_1_243 1e0
 LO BND u_1_244 2e-1
 UP BND u_1_244 1e0
 LO BND u_1_245 2e-1
 UP BND u_1_245 1e0
 LO BND u_1_246 2e-1
 UP BND u_1_246 1e0
 LO BND u_1_247 2e-1
 UP BND u_1_247 1e0
 LO BND u_1_248 2e-1
 UP BND u_1_248 1e0
 LO BND u_1_249 2e-1
 UP BND u_1_249 1e0
 LO BND u_1_250 2e-1
 UP BND u_1_250 1e0
 LO BND u_1_251 2e-1
 UP BND u_1_251 1e0
 LO BND u_1_252 2e-1
 UP BND u_1_252 1e0
 LO BND u_1_253 2e-1
 UP BND u_1_253 1e0
 LO BND u_1_254 2e-1
 UP BND u_1_254 1e0
 LO BND u_1_255 2e-1
 UP BND u_1_255 1e0
 LO BND u_1_256 2e-1
 UP BND u_1_256 1e0
 LO BND u_1_257 2e-1
 UP BND u_1_257 1e0
 LO BND u_1_258 2e-1
 UP BND u_1_258 1e0
 LO BND u_1_259 2e-1
 UP BND u_1_259 1e0
 LO BND u_1_260 2e-1
 UP BND u_1_260 1e0
 LO BND u_1_261 2e-1
 UP BND u_1_261 1e0
 LO BND u_1_262 2e-1
 UP BND u_1_262 1e0
 LO BND u_1_263 2e-1
 UP BND u_1_263 1e0
 LO BND u_1_264 2e-1
 UP BND u_1_264 1e0
 LO BND u_1_265 2e-1
 UP BND u_1_265 1e0
 LO BND u_1_266 2e-1
 UP BND u_1_266 1e0
 LO BND u_1_267 2e-1
 UP BND u_1_267 1e0
 LO BND u_1_268 2e-1
 UP BND u_1_268 1e0
 LO BND u_1_269 2e-1
 UP BND u_1_269 1e0
 LO BND u_1_270 2e-1
 UP BND u_1_270 1e0
 LO BND u_1_271 2e-1
 UP BND u_1_271 1e0
 LO BND u_1_272 2e-1
 UP BND u_1_272 1e0
 LO BND u_1_273 2e-1
 UP BND u_1_273 1e0
 LO BND u_1_274 2e-1
 UP BND u_1_274 1e0
 LO BND u_1_275 2e-1
 UP BND u_1_275 1e0
 LO BND u_1_276 2e-1
 UP BND u_1_276 1e0
 LO BND u_1_277 2e-1
 UP BND u_1_277 1e0
 LO BND u_1_278 2e-1
 UP BND u_1_278 1e0
 LO BND u_1_279 2e-1
 UP BND u_1_279 1e0
 LO BND u_1_280 2e-1
 UP BND u_1_280 1e0
 LO BND u_1_281 2e-1
 UP BND u_1_281 1e0
 LO BND u_1_282 2e-1
 UP BND u_1_282 1e0
 LO BND u_1_283 2e-1
 UP BND u_1_283 1e0
 LO BND u_1_284 2e-1
 UP BND u_1_284 1e0
 LO BND u_1_285 2e-1
 UP BND u_1_285 1e0
 LO BND u_1_286 2e-1
 UP BND u_1_286 1e0
 LO BND u_1_287 2e-1
 UP BND u_1_287 1e0
 LO BND u_1_288 2e-1
 UP BND u_1_288 1e0
 LO BND u_1_289 2e-1
 UP BND u_1_289 1e0
 LO BND u_1_290 2e-1
 UP BND u_1_290 1e0
 LO BND u_1_291 2e-1
 UP BND u_1_291 1e0
 LO BND u_1_292 2e-1
 UP BND u_1_292 1e0
 LO BND u_1_293 2e-1
 UP BND u_1_293 1e0
 LO BND u_1_294 2e-1
 UP BND u_1_294 1e0
 LO BND u_1_295 2e-1
 UP BND u_1_295 1e0
 LO BND u_1_296 2e-1
 UP BND u_1_296 1e0
 LO BND u_1_297 2e-1
 UP BND u_1_297 1e0
 LO BND u_1_298 2e-1
 UP BND u_1_298 1e0
 LO BND u_1_299 2e-1
 UP BND u_1_299 1e0
 LO BND u_1_300 2e-1
 UP BND u_1_300 1e0
 LO BND u_1_301 2e-1
 UP BND u_1_301 1e0
 LO BND u_1_302 2e-1
 UP BND u_1_302 1e0
 LO BND u_1_303 2e-1
 UP BND u_1_303 1e0
 LO BND u_1_304 2e-1
 UP BND u_1_304 1e0
 LO BND u_1_305 2e-1
 UP BND u_1_305 1e0
 LO BND u_1_306 2e-1
 UP BND u_1_306 1e0
 LO BND u_1_307 2e-1
 UP BND u_1_307 1e0
 LO BND u_1_308 2e-1
 UP BND u_1_308 1e0
 LO BND u_1_309 2e-1
 UP BND u_1_309 1e0
 LO BND u_1_310 2e-1
 UP BND u_1_310 1e0
 LO BND u_1_311 2e-1
 UP BND u_1_311 1e0
 LO BND u_1_312 2e-1
 UP BND u_1_312 1e0
 LO BND u_1_313 2e-1
 UP BND u_1_313 1e0
 LO BND u_1_314 2e-1
 UP BND u_1_314 1e0
 LO BND u_1_315 2e-1
 UP BND u_1_315 1e0
 LO BND u_1_316 2e-1
 UP BND u_1_316 1e0
 LO BND u_1_317 2e-1
 UP BND u_1_317 1e0
 LO BND u_1_318 2e-1
 UP BND u_1_318 1e0
 LO BND u_1_319 2e-1
 UP BND u_1_319 1e0
 LO BND u_1_320 2e-1
 UP BND u_1_320 1e0
 LO BND u_1_321 2e-1
 UP BND u_1_321 1e0
 LO BND u_1_322 2e-1
 UP BND u_1_322 1e0
 LO BND u_1_323 2e-1
 UP BND u_1_323 1e0
 LO BND u_1_324 2e-1
 UP BND u_1_324 1e0
 LO BND u_1_325 2e-1
 UP BND u_1_325 1e0
 LO BND u_1_326 2e-1
 UP BND u_1_326 1e0
 LO BND u_1_327 2e-1
 UP BND u_1_327 1e0
 LO BND u_1_328 2e-1
 UP BND u_1_328 1e0
 LO BND u_1_329 2e-1
 UP BND u_1_329 1e0
 LO BND u_1_330 2e-1
 UP BND u_1_330 1e0
 LO BND u_1_331 2e-1
 UP BND u_1_331 1e0
 LO BND u_1_332 2e-1
 UP BND u_1_332 1e0
 LO BND u_1_333 2e-1
 UP BND u_1_333 1e0
 LO BND u_1_334 2e-1
 UP BND u_1_334 1e0
 LO BND u_1_335 2e-1
 UP BND u_1_335 1e0
 LO BND u_1_336 2e-1
 UP BND u_1_336 1e0
 LO BND u_1_337 2e-1
 UP BND u_1_337 1e0
 LO BND u_1_338 2e-1
 UP BND u_1_338 1e0
 LO BND u_1_339 2e-1
 UP BND u_1_339 1e0
 LO BND u_1_340 2e-1
 UP BND u_1_340 1e0
 LO BND u_1_341 2e-1
 UP BND u_1_341 1e0
 LO BND u_1_342 2e-1
 UP BND u_1_342 1e0
 LO BND u_1_343 2e-1
 UP BND u_1_343 1e0
 LO BND u_1_344 2e-1
 UP BND u_1_344 1e0
 LO BND u_1_345 2e-1
 UP BND u_1_345 1e0
 LO BND u_1_346 2e-1
 UP BND u_1_346 1e0
 LO BND u_1_347 2e-1
 UP BND u_1_347 1e0
 LO BND u_1_348 2e-1
 UP BND u_1_348 1e0
 LO BND u_1_349 2e-1
 UP BND u_1_349 1e0
 LO BND u_1_350 2e-1
 UP BND u_1_350 1e0
 LO BND u_1_351 2e-1
 UP BND u_1_351 1e0
 LO BND u_1_352 2e-1
 UP BND u_1_352 1e0
 LO BND u_1_353 2e-1
 UP BND u_1_353 1e0
 LO BND u_1_354 2e-1
 UP BND u_1_354 1e0
 LO BND u_1_355 2e-1
 UP BND u_1_355 1e0
 LO BND u_1_356 2e-1
 UP BND u_1_356 1e0
 LO BND u_1_357 2e-1
 UP BND u_1_357 1e0
 LO BND u_1_358 2e-1
 UP BND u_1_358 1e0
 LO BND u_1_359 2e-1
 UP BND u_1_359 1e0
 LO BND u_1_360 2e-1
 UP BND u_1_360 1e0
 LO BND u_1_361 2e-1
 UP BND u_1_361 1e0
 LO BND u_1_362 2e-1
 UP BND u_1_362 1e0
 LO BND u_1_363 2e-1
 UP BND u_1_363 1e0
 LO BND u_1_364 2e-1
 UP BND u_1_364 1e0
 LO BND u_1_365 2e-1
 UP BND u_1_365 1e0
 LO BND u_1_366 2e-1
 UP BND u_1_366 1e0
 LO BND u_1_367 2e-1
 UP BND u_1_367 1e0
 LO BND u_1_368 2e-1
 UP BND u_1_368 1e0
 LO BND u_1_369 2e-1
 UP BND u_1_369 1e0
 LO BND u_1_370 2e-1
 UP BND u_1_370 1e0
 LO BND u_1_371 2e-1
 UP BND u_1_371 1e0
 LO BND u_1_372 2e-1
 UP BND u_1_372 1e0
 LO BND u_1_373 2e-1
 UP BND u_1_373 1e0
 LO BND u_1_374 2e-1
 UP BND u_1_374 1e0
 LO BND u_1_375 2e-1
 UP BND u_1_375 1e0
 LO BND u_1_376 2e-1
 UP BND u_1_376 1e0
 LO BND u_1_377 2e-1
 UP BND u_1_377 1e0
 LO BND u_1_378 2e-1
 UP BND u_1_378 1e0
 LO BND u_1_379 2e-1
 UP BND u_1_379 1e0
 LO BND u_1_380 2e-1
 UP BND u_1_380 1e0
 LO BND u_1_381 2e-1
 UP BND u_1_381 1e0
 LO BND u_1_382 2e-1
 UP BND u_1_382 1e0
 LO BND u_1_383 2e-1
 UP BND u_1_383 1e0
 LO BND u_1_384 2e-1
 UP BND u_1_384 1e0
 LO BND u_1_385 2e-1
 UP BND u_1_385 1e0
 LO BND u_1_386 2e-1
 UP BND u_1_386 1e0
 LO BND u_1_387 2e-1
 UP BND u_1_387 1e0
 LO BND u_1_388 2e-1
 UP BND u_1_388 1e0
 LO BND u_1_389 2e-1
 UP BND u_1_389 1e0
 LO BND u_1_390 2e-1
 UP BND u_1_390 1e0
 LO BND u_1_391 2e-1
 UP BND u_1_391 1e0
 LO BND u_1_392 2e-1
 UP BND u_1_392 1e0
 LO BND u_1_393 2e-1
 UP BND u_1_393 1e0
 LO BND u_1_394 2e-1
 UP BND u_1_394 1e0
 LO BND u_1_395 2e-1
 UP BND u_1_395 1e0
 LO BND u_1_396 2e-1
 UP BND u_1_396 1e0
 LO BND u_1_397 2e-1
 UP BND u_1_397 1e0
 LO BND u_1_398 2e-1
 UP BND u_1_398 1e0
 LO BND u_1_399 2e-1
 UP BND u_1_399 1e0
 LO BND u_1_400 2e-1
 UP BND u_1_400 1e0
 LO BND u_1_401 2e-1
 UP BND u_1_401 1e0
 LO BND u_1_402 2e-1
 UP BND u_1_402 1e0
 LO BND u_1_403 2e-1
 UP BND u_1_403 1e0
 LO BND u_1_404 2e-1
 UP BND u_1_404 1e0
 LO BND u_1_405 2e-1
 UP BND u_1_405 1e0
 LO BND u_1_406 2e-1
 UP BND u_1_406 1e0
 LO BND u_1_407 2e-1
 UP BND u_1_407 1e0
 LO BND u_1_408 2e-1
 UP BND u_1_408 1e0
 LO BND u_1_409 2e-1
 UP BND u_1_409 1e0
 LO BND u_1_410 2e-1
 UP BND u_1_410 1e0
 LO BND u_1_411 2e-1
 UP BND u_1_411 1e0
 LO BND u_1_412 2e-1
 UP BND u_1_412 1e0
 LO BND u_1_413 2e-1
 UP BND u_1_413 1e0
 LO BND u_1_414 2e-1
 UP BND u_1_414 1e0
 LO BND u_1_415 2e-1
 UP BND u_1_415 1e0
 LO BND u_1_416 2e-1
 UP BND u_1_416 1e0
 LO BND u_1_417 2e-1
 UP BND u_1_417 1e0
 LO BND u_1_418 2e-1
 UP BND u_1_418 1e0
 LO BND u_1_419 2e-1
 UP BND u_1_419 1e0
 LO BND u_1_420 2e-1
 UP BND u_1_420 1e0
 LO BND u_1_421 2e-1
 UP BND u_1_421 1e0
 LO BND u_1_422 2e-1
 UP BND u_1_422 1e0
 LO BND u_1_423 2e-1
 UP BND u_1_423 1e0
 LO BND u_1_424 2e-1
 UP BND u_1_424 1e0
 LO BND u_1_425 2e-1
 UP BND u_1_425 1e0
 LO BND u_1_426 2e-1
 UP BND u_1_426 1e0
 LO BND u_1_427 2e-1
 UP BND u_1_427 1e0
 LO BND u_1_428 2e-1
 UP BND u_1_428 1e0
 LO BND u_1_429 2e-1
 UP BND u_1_429 1e0
 LO BND u_1_430 2e-1
 UP BND u_1_430 1e0
 LO BND u_1_431 2e-1
 UP BND u_1_431 1e0
 LO BND u_1_432 2e-1
 UP BND u_1_432 1e0
 LO BND u_1_433 2e-1
 UP BND u_1_433 1e0
 LO BND u_1_434 2e-1
 UP BND u_1_434 1e0
 LO BND u_1_435 2e-1
 UP BND u_1_435 1e0
 LO BND u_1_436 2e-1
 UP BND u_1_436 1e0
 LO BND u_1_437 2e-1
 UP BND u_1_437 1e0
 LO BND u_1_438 2e-1
 UP BND u_1_438 1e0
 LO BND u_1_439 2e-1
 UP BND u_1_439 1e0
 LO BND u_1_440 2e-1
 UP BND u_1_440 1e0
 LO BND u_1_441 2e-1
 UP BND u_1_441 1e0
 LO BND u_1_442 2e-1
 UP BND u_1_442 1e0
 LO BND u_1_443 2e-1
 UP BND u_1_443 1e0
 LO BND u_1_444 2e-1
 UP BND u_1_444 1e0
 LO BND u_1_445 2e-1
 UP BND u_1_445 1e0
 LO BND u_1_446 2e-1
 UP BND u_1_446 1e0
 LO BND u_1_447 2e-1
 UP BND u_1_447 1e0
 LO BND u_1_448 2e-1
 UP BND u_1_448 1e0
 LO BND u_1_449 2e-1
 UP BND u_1_449 1e0
 LO BND u_1_450 2e-1
 UP BND u_1_450 1e0
 LO BND u_1_451 2e-1
 UP BND u_1_451 1e0
 LO BND u_1_452 2e-1
 UP BND u_1_452 1e0
 LO BND u_1_453 2e-1
 UP BND u_1_453 1e0
 LO BND u_1_454 2e-1
 UP BND u_1_454 1e0
 LO BND u_1_455 2e-1
 UP BND u_1_455 1e0
 LO BND u_1_456 2e-1
 UP BND u_1_456 1e0
 LO BND u_1_457 2e-1
 UP BND u_1_457 1e0
 LO BND u_1_458 2e-1
 UP BND u_1_458 1e0
 LO BND u_1_459 2e-1
 UP BND u_1_459 1e0
 LO BND u_2_1 2e-1
 UP BND u_2_1 1e0
 LO BND u_2_2 2e-1
 UP BND u_2_2 1e0
 LO BND u_2_3 2e-1
 UP BND u_2_3 1e0
 LO BND u_2_4 2e-1
 UP BND u_2_4 1e0
 LO BND u_2_5 2e-1
 UP BND u_2_5 1e0
 LO BND u_2_6 2e-1
 UP BND u_2_6 1e0
 LO BND u_2_7 2e-1
 UP BND u_2_7 1e0
 LO BND u_2_8 2e-1
 UP BND u_2_8 1e0
 LO BND u_2_9 2e-1
 UP BND u_2_9 1e0
 LO BND u_2_10 2e-1
 UP BND u_2_10 1e0
 LO BND u_2_11 2e-1
 UP BND u_2_11 1e0
 LO BND u_2_12 2e-1
 UP BND u_2_12 1e0
 LO BND u_2_13 2e-1
 UP BND u_2_13 1e0
 LO BND u_2_14 2e-1
 UP BND u_2_14 1e0
 LO BND u_2_15 2e-1
 UP BND u_2_15 1e0
 LO BND u_2_16 2e-1
 UP BND u_2_16 1e0
 LO BND u_2_17 2e-1
 UP BND u_2_17 1e0
 LO BND u_2_18 2e-1
 UP BND u_2_18 1e0
 LO BND u_2_19 2e-1
 UP BND u_2_19 1e0
 LO BND u_2_20 2e-1
 UP BND u_2_20 1e0
 LO BND u_2_21 2e-1
 UP BND u_2_21 1e0
 LO BND u_2_22 2e-1
 UP BND u_2_22 1e0
 LO BND u_2_23 2e-1
 UP BND u_2_23 1e0
 LO BND u_2_24 2e-1
 UP BND u_2_24 1e0
 LO BND u_2_25 2e-1
 UP BND u_2_25 1e0
 LO BND u_2_26 2e-1
 UP BND u_2_26 1e0
 LO BND u_2_27 2e-1
 UP BND u_2_27 1e0
 LO BND u_2_28 2e-1
 UP BND u_2_28 1e0
 LO BND u_2_29 2e-1
 UP BND u_2_29 1e0
 LO BND u_2_30 2e-1
 UP BND u_2_30 1e0
 LO BND u_2_31 2e-1
 UP BND u_2_31 1e0
 LO BND u_2_32 2e-1
 UP BND u_2_32 1e0
 LO BND u_2_33 2e-1
 UP BND u_2_33 1e0
 LO BND u_2_34 2e-1
 UP BND u_2_34 1e0
 LO BND u_2_35 2e-1
 UP BND u_2_35 1e0
 LO BND u_2_36 2e-1
 UP BND u_2_36 1e0
 LO BND u_2_37 2e-1
 UP BND u_2_37 1e0
 LO BND u_2_38 2e-1
 UP BND u_2_38 1e0
 LO BND u_2_39 2e-1
 UP BND u_2_39 1e0
 LO BND u_2_40 2e-1
 UP BND u_2_40 1e0
 LO BND u_2_41 2e-1
 UP BND u_2_41 1e0
 LO BND u_2_42 2e-1
 UP BND u_2_42 1e0
 LO BND u_2_43 2e-1
 UP BND u_2_43 1e0
 LO BND u_2_44 2e-1
 UP BND u_2_44 1e0
 LO BND u_2_45 2e-1
 UP BND u_2_45 1e0
 LO BND u_2_46 2e-1
 UP BND u_2_46 1e0
 LO BND u_2_47 2e-1
 UP BND u_2_47 1e0
 LO BND u_2_48 2e-1
 UP BND u_2_48 1e0
 LO BND u_2_49 2e-1
 UP BND u_2_49 1e0
 LO BND u_2_50 2e-1
 UP BND u_2_50 1e0
 LO BND u_2_51 2e-1
 UP BND u_2_51 1e0
 LO BND u_2_52 2e-1
 UP BND u_2_52 1e0
 LO BND u_2_53 2e-1
 UP BND u_2_53 1e0
 LO BND u_2_54 2e-1
 UP BND u_2_54 1e0
 LO BND u_2_55 2e-1
 UP BND u_2_55 1e0
 LO BND u_2_56 2e-1
 UP BND u_2_56 1e0
 LO BND u_2_57 2e-1
 UP BND u_2_57 1e0
 LO BND u_2_58 2e-1
 UP BND u_2_58 1e0
 LO BND u_2_59 2e-1
 UP BND u_2_59 1e0
 LO BND u_2_60 2e-1
 UP BND u_2_60 1e0
 LO BND u_2_61 2e-1
 UP BND u_2_61 1e0
 LO BND u_2_62 2e-1
 UP BND u_2_62 1e0
 LO BND u_2_63 2e-1
 UP BND u_2_63 1e0
 LO BND u_2_64 2e-1
 UP BND u_2_64 1e0
 LO BND u_2_65 2e-1
 UP BND u_2_65 1e0
 LO BND u_2_66 2e-1
 UP BND u_2_66 1e0
 LO BND u_2_67 2e-1
 UP BND u_2_67 1e0
 LO BND u_2_68 2e-1
 UP BND u_2_68 1e0
 LO BND u_2_69 2e-1
 UP BND u_2_69 1e0
 LO BND u_2_70 2e-1
 UP BND u_2_70 1e0
 LO BND u_2_71 2e-1
 UP BND u_2_71 1e0
 LO BND u_2_72 2e-1
 UP BND u_2_72 1e0
 LO BND u_2_73 2e-1
 UP BND u_2_73 1e0
 LO BND u_2_74 2e-1
 UP BND u_2_74 1e0
 LO BND u_2_75 2e-1
 UP BND u_2_75 1e0
 LO BND u_2_76 2e-1
 UP BND u_2_76 1e0
 LO BND u_2_77 2e-1
 UP BND u_2_77 1e0
 LO BND u_2_78 2e-1
 UP BND u_2_78 1e0
 LO BND u_2_79 2e-1
 UP BND u_2_79 1e0
 LO BND u_2_80 2e-1
 UP BND u_2_80 1e0
 LO BND u_2_81 2e-1
 UP BND u_2_81 1e0
 LO BND u_2_82 2e-1
 UP BND u_2_82 1e0
 LO BND u_2_83 2e-1
 UP BND u_2_83 1e0
 LO BND u_2_84 2e-1
 UP BND u_2_84 1e0
 LO BND u_2_85 2e-1
 UP BND u_2_85 1e0
 LO BND u_2_86 2e-1
 UP BND u_2_86 1e0
 LO BND u_2_87 2e-1
 UP BND u_2_87 1e0
 LO BND u_2_88 2e-1
 UP BND u_2_88 1e0
 LO BND u_2_89 2e-1
 UP BND u_2_89 1e0
 LO BND u_2_90 2e-1
 UP BND u_2_90 1e0
 LO BND u_2_91 2e-1
 UP BND u_2_91 1e0
 LO BND u_2_92 2e-1
 UP BND u_2_92 1e0
 LO BND u_2_93 2e-1
 UP BND u_2_93 1e0
 LO BND u_2_94 2e-1
 UP BND u_2_94 1e0
 LO BND u_2_95 2e-1
 UP BND u_2_95 1e0
 LO BND u_2_96 2e-1
 UP BND u_2_96 1e0
 LO BND u_2_97 2e-1
 UP BND u_2_97 1e0
 LO BND u_2_98 2e-1
 UP BND u_2_98 1e0
 LO BND u_2_99 2e-1
 UP BND u_2_99 1e0
 LO BND u_2_100 2e-1
 UP BND u_2_100 1e0
 LO BND u_2_101 2e-1
 UP BND u_2_101 1e0
 LO BND u_2_102 2e-1
 UP BND u_2_102 1e0
 LO BND u_2_103 2e-1
 UP BND u_2_103 1e0
 LO BND u_2_104 2e-1
 UP BND u_2_104 1e0
 LO BND u_2_105 2e-1
 UP BND u_2_105 1e0
 LO BND u_2_106 2e-1
 UP BND u_2_106 1e0
 LO BND u_2_107 2e-1
 UP BND u_2_107 1e0
 LO BND u_2_108 2e-1
 UP BND u_2_108 1e0
 LO BND u_2_109 2e-1
 UP BND u_2_109 1e0
 LO BND u_2_110 2e-1
 UP BND u_2_110 1e0
 LO BND u_2_111 2e-1
 UP BND u_2_111 1e0
 LO BND u_2_112 2e-1
 UP BND u_2_112 1e0
 LO BND u_2_113 2e-1
 UP BND u_2_113 1e0
 LO BND u_2_114 2e-1
 UP BND u_2_114 1e0
 LO BND u_2_115 2e-1
 UP BND u_2_115 1e0
 LO BND u_2_116 2e-1
 UP BND u_2_116 1e0
 LO BND u_2_117 2e-1
 UP BND u_2_117 1e0
 LO BND u_2_118 2e-1
 UP BND u_2_118 1e0
 LO BND u_2_119 2e-1
 UP BND u_2_119 1e0
 LO BND u_2_120 2e-1
 UP BND u_2_120 1e0
 LO BND u_2_121 2e-1
 UP BND u_2_121 1e0
 LO BND u_2_122 2e-1
 UP BND u_2_122 1e0
 LO BND u_2_123 2e-1
 UP BND u_2_123 1e0
 LO BND u_2_124 2e-1
 UP BND u_2_124 1e0
 LO BND u_2_125 2e-1
 UP BND u_2_125 1e0
 LO BND u_2_126 2e-1
 UP BND u_2_126 1e0
 LO BND u_2_127 2e-1
 UP BND u_2_127 1e0
 LO BND u_2_128 2e-1
 UP BND u_2_128 1e0
 LO BND u_2_129 2e-1
 UP BND u_2_129 1e0
 LO BND u_2_130 2e-1
 UP BND u_2_130 1e0
 LO BND u_2_131 2e-1
 UP BND u_2_131 1e0
 LO BND u_2_132 2e-1
 UP BND u_2_132 1e0
 LO BND u_2_133 2e-1
 UP BND u_2_133 1e0
 LO BND u_2_134 2e-1
 UP BND u_2_134 1e0
 LO BND u_2_135 2e-1
 UP BND u_2_135 1e0
 LO BND u_2_136 2e-1
 UP BND u_2_136 1e0
 LO BND u_2_137 2e-1
 UP BND u_2_137 1e0
 LO BND u_2_138 2e-1
 UP BND u_2_138 1e0
 LO BND u_2_139 2e-1
 UP BND u_2_139 1e0
 LO BND u_2_140 2e-1
 UP BND u_2_140 1e0
 LO BND u_2_141 2e-1
 UP BND u_2_141 1e0
 LO BND u_2_142 2e-1
 UP BND u_2_142 1e0
 LO BND u_2_143 2e-1
 UP BND u_2_143 1e0
 LO BND u_2_144 2e-1
 UP BND u_2_144 1e0
 LO BND u_2_145 2e-1
 UP BND u_2_145 1e0
 LO BND u_2_146 2e-1
 UP BND u_2_146 1e0
 LO BND u_2_147 2e-1
 UP BND u_2_147 1e0
 LO BND u_2_148 2e-1
 UP BND u_2_148 1e0
 LO BND u_2_149 2e-1
 UP BND u_2_149 1e0
 LO BND u_2_150 2e-1
 UP BND u_2_150 1e0
 LO BND u_2_151 2e-1
 UP BND u_2_151 1e0
 LO BND u_2_152 2e-1
 UP BND u_2_152 1e0
 LO BND u_2_153 2e-1
 UP BND u_2_153 1e0
 LO BND u_2_154 2e-1
 UP BND u_2_154 1e0
 LO BND u_2_155 2e-1
 UP BND u_2_155 1e0
 LO BND u_2_156 2e-1
 UP BND u_2_156 1e0
 LO BND u_2_157 2e-1
 UP BND u_2_157 1e0
 LO BND u_2_158 2e-1
 UP BND u_2_158 1e0
 LO BND u_2_159 2e-1
 UP BND u_2_159 1e0
 LO BND u_2_160 2e-1
 UP BND u_2_160 1e0
 LO BND u_2_161 2e-1
 UP BND u_2_161 1e0
 LO BND u_2_162 2e-1
 UP BND u_2_162 1e0
 LO BND u_2_163 2e-1
 UP BND u_2_163 1e0
 LO BND u_2_164 2e-1
 UP BND u_2_164 1e0
 LO BND u_2_165 2e-1
 UP BND u_2_165 1e0
 LO BND u_2_166 2e-1
 UP BND u_2_166 1e0
 LO BND u_2_167 2e-1
 UP BND u_2_167 1e0
 LO BND u_2_168 2e-1
 UP BND u_2_168 1e0
 LO BND u_2_169 2e-1
 UP BND u_2_169 1e0
 LO BND u_2_170 2e-1
 UP BND u_2_170 1e0
 LO BND u_2_171 2e-1
 UP BND u_2_171 1e0
 LO BND u_2_172 2e-1
 UP BND u_2_172 1e0
 LO BND u_2_173 2e-1
 UP BND u_2_173 1e0
 LO BND u_2_174 2e-1
 UP BND u_2_174 1e0
 LO BND u_2_175 2e-1
 UP BND u_2_175 1e0
 LO BND u_2_176 2e-1
 UP BND u_2_176 1e0
 LO BND u_2_177 2e-1
 UP BND u_2_177 1e0
 LO BND u_2_178 2e-1
 UP BND u_2_178 1e0
 LO BND u_2_179 2e-1
 UP BND u_2_179 1e0
 LO BND u_2_180 2e-1
 UP BND u_2_180 1e0
 LO BND u_2_181 2e-1
 UP BND u_2_181 1e0
 LO BND u_2_182 2e-1
 UP BND u_2_182 1e0
 LO BND u_2_183 2e-1
 UP BND u_2_183 1e0
 LO BND u_2_184 2e-1
 UP BND u_2_184 1e0
 LO BND u_2_185 2e-1
 UP BND u_2_185 1e0
 LO BND u_2_186 2e-1
 UP BND u_2_186 1e0
 LO BND u_2_187 2e-1
 UP BND u_2_187 1e0
 LO BND u_2_188 2e-1
 UP BND u_2_188 1e0
 LO BND u_2_189 2e-1
 UP BND u_2_189 1e0
 LO BND u_2_190 2e-1
 UP BND u_2_190 1e0
 LO BND u_2_191 2e-1
 UP BND u_2_191 1e0
 LO BND u_2_192 2e-1
 UP BND u_2_192 1e0
 LO BND u_2_193 2e-1
 UP BND u_2_193 1e0
 LO BND u_2_194 2e-1
 UP BND u_2_194 1e0
 LO BND u_2_195 2e-1
 UP BND u_2_195 1e0
 LO BND u_2_196 2e-1
 UP BND u_2_196 1e0
 LO BND u_2_197 2e-1
 UP BND u_2_197 1e0
 LO BND u_2_198 2e-1
 UP BND u_2_198 1e0
 LO BND u_2_199 2e-1
 UP BND u_2_199 1e0
 LO BND u_2_200 2e-1
 UP BND u_2_200 1e0
 LO BND u_2_201 2e-1
 UP BND u_2_201 1e0
 LO BND u_2_202 2e-1
 UP BND u_2_202 1e0
 LO BND u_2_203 2e-1
 UP BND u_2_203 1e0
 LO BND u_2_204 2e-1
 UP BND u_2_204 1e0
 LO BND u_2_205 2e-1
 UP BND u_2_205 1e0
 LO BND u_2_206 2e-1
 UP BND u_2_206 1e0
 LO BND u_2_207 2e-1
 UP BND u_2_207 1e0
 LO BND u_2_208 2e-1
 UP BND u_2_208 1e0
 LO BND u_2_209 2e-1
 UP BND u_2_209 1e0
 LO BND u_2_210 2e-1
 UP BND u_2_210 1e0
 LO BND u_2_211 2e-1
 UP BND u_2_211 1e0
 LO BND u_2_212 2e-1
 UP BND u_2_212 1e0
 LO BND u_2_213 2e-1
 UP BND u_2_213 1e0
 LO BND u_2_214 2e-1
 UP BND u_2_214 1e0
 LO BND u_2_215 2e-1
 UP BND u_2_215 1e0
 LO BND u_2_216 2e-1
 UP BND u_2_216 1e0
 LO BND u_2_217 2e-1
 UP BND u_2_217 1e0
 LO BND u_2_218 2e-1
 UP BND u_2_218 1e0
 LO BND u_2_219 2e-1
 UP BND u_2_219 1e0
 LO BND u_2_220 2e-1
 UP BND u_2_220 1e0
 LO BND u_2_221 2e-1
 UP BND u_2_221 1e0
 LO BND u_2_222 2e-1
 UP BND u_2_222 1e0
 LO BND u_2_223 2e-1
 UP BND u_2_223 1e0
 LO BND u_2_224 2e-1
 UP BND u_2_224 1e0
 LO BND u_2_225 2e-1
 UP BND u_2_225 1e0
 LO BND u_2_226 2e-1
 UP BND u_2_226 1e0
 LO BND u_2_227 2e-1
 UP BND u_2_227 1e0
 LO BND u_2_228 2e-1
 UP BND u_2_228 1e0
 LO BND u_2_229 2e-1
 UP BND u_2_229 1e0
 LO BND u_2_230 2e-1
 UP BND u_2_230 1e0
 LO BND u_2_231 2e-1
 UP BND u_2_231 1e0
 LO BND u_2_232 2e-1
 UP BND u_2_232 1e0
 LO BND u_2_233 2e-1
 UP BND u_2_233 1e0
 LO BND u_2_234 2e-1
 UP BND u_2_234 1e0
 LO BND u_2_235 2e-1
 UP BND u_2_235 1e0
 LO BND u_2_236 2e-1
 UP BND u_2_236 1e0
 LO BND u_2_237 2e-1
 UP BND u_2_237 1e0
 LO BND u_2_238 2e-1
 UP BND u_2_238 1e0
 LO BND u_2_239 2e-1
 UP BND u_2_239 1e0
 LO BND u_2_240 2e-1
 UP BND u_2_240 1e0
 LO BND u_2_241 2e-1
 UP BND u_2_241 1e0
 LO BND u_2_242 2e-1
 UP BND u_2_242 1e0
 LO BND u_2_243 2e-1
 UP BND u_2_243 1e0
 LO BND u_2_244 2e-1
 UP BND u_2_244 1e0
 LO BND u_2_245 2e-1
 UP BND u_2_245 1e0
 LO BND u_2_246 2e-1
 UP BND u_2_246 1e0
 LO BND u_2_247 2e-1
 UP BND u_2_247 1e0
 LO BND u_2_248 2e-1
 UP BND u_2_248 1e0
 LO BND u_2_249 2e-1
 UP BND u_2_249 1e0
 LO BND u_2_250 2e-1
 UP BND u_2_250 1e0
 LO BND u_2_251 2e-1
 UP BND u_2_251 1e0
 LO BND u_2_252 2e-1
 UP BND u_2_252 1e0
 LO BND u_2_253 2e-1
 UP BND u_2_253 1e0
 LO BND u_2_254 2e-1
 UP BND u_2_254 1e0
 LO BND u_2_255 2e-1
 UP BND u_2_255 1e0
 LO BND u_2_256 2e-1
 UP BND u_2_256 1e0
 LO BND u_2_257 2e-1
 UP BND u_2_257 1e0
 LO BND u_2_258 2e-1
 UP BND u_2_258 1e0
 LO BND u_2_259 2e-1
 UP BND u_2_259 1e0
 LO BND u_2_260 2e-1
 UP BND u_2_260 1e0
 LO BND u_2_261 2e-1
 UP BND u_2_261 1e0
 LO BND u_2_262 2e-1
 UP BND u_2_262 1e0
 LO BND u_2_263 2e-1
 UP BND u_2_263 1e0
 LO BND u_2_264 2e-1
 UP BND u_2_264 1e0
 LO BND u_2_265 2e-1
 UP BND u_2_265 1e0
 LO BND u_2_266 2e-1
 UP BND u_2_266 1e0
 LO BND u_2_267 2e-1
 UP BND u_2_267 1e0
 LO BND u_2_268 2e-1
 UP BND u_2_268 1e0
 LO BND u_2_269 2e-1
 UP BND u_2_269 1e0
 LO BND u_2_270 2e-1
 UP BND u_2_270 1e0
 LO BND u_2_271 2e-1
 UP BND u_2_271 1e0
 LO BND u_2_272 2e-1
 UP BND u_2_272 1e0
 LO BND u_2_273 2e-1
 UP BND u_2_273 1e0
 LO BND u_2_274 2e-1
 UP BND u_2_274 1e0
 LO BND u_2_275 2e-1
 UP BND u_2_275 1e0
 LO BND u_2_276 2e-1
 UP BND u_2_276 1e0
 LO BND u_2_277 2e-1
 UP BND u_2_277 1e0
 LO BND u_2_278 2e-1
 UP BND u_2_278 1e0
 LO BND u_2_279 2e-1
 UP BND u_2_279 1e0
 LO BND u_2_280 2e-1
 UP BND u_2_280 1e0
 LO BND u_2_281 2e-1
 UP BND u_2_281 1e0
 LO BND u_2_282 2e-1
 UP BND u_2_282 1e0
 LO BND u_2_283 2e-1
 UP BND u_2_283 1e0
 LO BND u_2_284 2e-1
 UP BND u_2_284 1e0
 LO BND u_2_285 2e-1
 UP BND u_2_285 1e0
 LO BND u_2_286 2e-1
 UP BND u_2_286 1e0
 LO BND u_2_287 2e-1
 UP BND u_2_287 1e0
 LO BND u_2_288 2e-1
 UP BND u_2_288 1e0
 LO BND u_2_289 2e-1
 UP BND u_2_289 1e0
 LO BND u_2_290 2e-1
 UP BND u_2_290 1e0
 LO BND u_2_291 2e-1
 UP BND u_2_291 1e0
 LO BND u_2_292 2e-1
 UP BND u_2_292 1e0
 LO BND u_2_293 2e-1
 UP BND u_2_293 1e0
 LO BND u_2_294 2e-1
 UP BND u_2_294 1e0
 LO BND u_2_295 2e-1
 UP BND u_2_295 1e0
 LO BND u_2_296 2e-1
 UP BND u_2_296 1e0
 LO BND u_2_297 2e-1
 UP BND u_2_297 1e0
 LO BND u_2_298 2e-1
 UP BND u_2_298 1e0
 LO BND u_2_299 2e-1
 UP BND u_2_299 1e0
 LO BND u_2_300 2e-1
 UP BND u_2_300 1e0
 LO BND u_2_301 2e-1
 UP BND u_2_301 1e0
 LO BND u_2_302 2e-1
 UP BND u_2_302 1e0
 LO BND u_2_303 2e-1
 UP BND u_2_303 1e0
 LO BND u_2_304 2e-1
 UP BND u_2_304 1e0
 LO BND u_2_305 2e-1
 UP BND u_2_305 1e0
 LO BND u_2_306 2e-1
 UP BND u_2_306 1e0
 LO BND u_2_307 2e-1
 UP BND u_2_307 1e0
 LO BND u_2_308 2e-1
 UP BND u_2_308 1e0
 LO BND u_2_309 2e-1
 UP BND u_2_309 1e0
 LO BND u_2_310 2e-1
 UP BND u_2_310 1e0
 LO BND u_2_311 2e-1
 UP BND u_2_311 1e0
 LO BND u_2_312 2e-1
 UP BND u_2_312 1e0
 LO BND u_2_313 2e-1
 UP BND u_2_313 1e0
 LO BND u_2_314 2e-1
 UP BND u_2_314 1e0
 LO BND u_2_315 2e-1
 UP BND u_2_315 1e0
 LO BND u_2_316 2e-1
 UP BND u_2_316 1e0
 LO BND u_2_317 2e-1
 UP BND u_2_317 1e0
 LO BND u_2_318 2e-1
 UP BND u_2_318 1e0
 LO BND u_2_319 2e-1
 UP BND u_2_319 1e0
 LO BND u_2_320 2e-1
 UP BND u_2_320 1e0
 LO BND u_2_321 2e-1
 UP BND u_2_321 1e0
 LO BND u_2_322 2e-1
 UP BND u_2_322 1e0
 LO BND u_2_323 2e-1
 UP BND u_2_323 1e0
 LO BND u_2_324 2e-1
 UP BND u_2_324 1e0
 LO BND u_2_325 2e-1
 UP BND u_2_325 1e0
 LO BND u_2_326 2e-1
 UP BND u_2_326 1e0
 LO BND u_2_327 2e-1
 UP BND u_2_327 1e0
 LO BND u_2_328 2e-1
 UP BND u_2_328 1e0
 LO BND u_2_329 2e-1
 UP BND u_2_329 1e0
 LO BND u_2_330 2e-1
 UP BND u_2_330 1e0
 LO BND u_2_331 2e-1
 UP BND u_2_331 1e0
 LO BND u_2_332 2e-1
 UP BND u_2_332 1e0
 LO BND u_2_333 2e-1
 UP BND u_2_333 1e0
 LO BND u_2_334 2e-1
 UP BND u_2_334 1e0
 LO BND u_2_335 2e-1
 UP BND u_2_335 1e0
 LO BND u_2_336 2e-1
 UP BND u_2_336 1e0
 LO BND u_2_337 2e-1
 UP BND u_2_337 1e0
 LO BND u_2_338 2e-1
 UP BND u_2_338 1e0
 LO BND u_2_339 2e-1
 UP BND u_2_339 1e0
 LO BND u_2_340 2e-1
 UP BND u_2_340 1e0
 LO BND u_2_341 2e-1
 UP BND u_2_341 1e0
 LO BND u_2_342 2e-1
 UP BND u_2_342 1e0
 LO BND u_2_343 2e-1
 UP BND u_2_343 1e0
 LO BND u_2_344 2e-1
 UP BND u_2_344 1e0
 LO BND u_2_345 2e-1
 UP BND u_2_345 1e0
 LO BND u_2_346 2e-1
 UP BND u_2_346 1e0
 LO BND u_2_347 2e-1
 UP BND u_2_347 1e0
 LO BND u_2_348 2e-1
 UP BND u_2_348 1e0
 LO BND u_2_349 2e-1
 UP BND u_2_349 1e0
 LO BND u_2_350 2e-1
 UP BND u_2_350 1e0
 LO BND u_2_351 2e-1
 UP BND u_2_351 1e0
 LO BND u_2_352 2e-1
 UP BND u_2_352 1e0
 LO BND u_2_353 2e-1
 UP BND u_2_353 1e0
 LO BND u_2_354 2e-1
 UP BND u_2_354 1e0
 LO BND u_2_355 2e-1
 UP BND u_2_355 1e0
 LO BND u_2_356 2e-1
 UP BND u_2_356 1e0
 LO BND u_2_357 2e-1
 UP BND u_2_357 1e0
 LO BND u_2_358 2e-1
 UP BND u_2_358 1e0
 LO BND u_2_359 2e-1
 UP BND u_2_359 1e0
 LO BND u_2_360 2e-1
 UP BND u_2_360 1e0
 LO BND u_2_361 2e-1
 UP BND u_2_361 1e0
 LO BND u_2_362 2e-1
 UP BND u_2_362 1e0
 LO BND u_2_363 2e-1
 UP BND u_2_363 1e0
 LO BND u_2_364 2e-1
 UP BND u_2_364 1e0
 LO BND u_2_365 2e-1
 UP BND u_2_365 1e0
 LO BND u_2_366 2e-1
 UP BND u_2_366 1e0
 LO BND u_2_367 2e-1
 UP BND u_2_367 1e0
 LO BND u_2_368 2e-1
 UP BND u_2_368 1e0
 LO BND u_2_369 2e-1
 UP BND u_2_369 1e0
 LO BND u_2_370 2e-1
 UP BND u_2_370 1e0
 LO BND u_2_371 2e-1
 UP BND u_2_371 1e0
 LO BND u_2_372 2e-1
 UP BND u_2_372 1e0
 LO BND u_2_373 2e-1
 UP BND u_2_373 1e0
 LO BND u_2_374 2e-1
 UP BND u_2_374 1e0
 LO BND u_2_375 2e-1
 UP BND u_2_375 1e0
 LO BND u_2_376 2e-1
 UP BND u_2_376 1e0
 LO BND u_2_377 2e-1
 UP BND u_2_377 1e0
 LO BND u_2_378 2e-1
 UP BND u_2_378 1e0
 LO BND u_2_379 2e-1
 UP BND u_2_379 1e0
 LO BND u_2_380 2e-1
 UP BND u_2_380 1e0
 LO BND u_2_381 2e-1
 UP BND u_2_381 1e0
 LO BND u_2_382 2e-1
 UP BND u_2_382 1e0
 LO BND u_2_383 2e-1
 UP BND u_2_383 1e0
 LO BND u_2_384 2e-1
 UP BND u_2_384 1e0
 LO BND u_2_385 2e-1
 UP BND u_2_385 1e0
 LO BND u_2_386 2e-1
 UP BND u_2_386 1e0
 LO BND u_2_387 2e-1
 UP BND u_2_387 1e0
 LO BND u_2_388 2e-1
 UP BND u_2_388 1e0
 LO BND u_2_389 2e-1
 UP BND u_2_389 1e0
 LO BND u_2_390 2e-1
 UP BND u_2_390 1e0
 LO BND u_2_391 2e-1
 UP BND u_2_391 1e0
 LO BND u_2_392 2e-1
 UP BND u_2_392 1e0
 LO BND u_2_393 2e-1
 UP BND u_2_393 1e0
 LO BND u_2_394 2e-1
 UP BND u_2_394 1e0
 LO BND u_2_395 2e-1
 UP BND u_2_395 1e0
 LO BND u_2_396 2e-1
 UP BND u_2_396 1e0
 LO BND u_2_397 2e-1
 UP BND u_2_397 1e0
 LO BND u_2_398 2e-1
 UP BND u_2_398 1e0
 LO BND u_2_399 2e-1
 UP BND u_2_399 1e0
 LO BND u_2_400 2e-1
 UP BND u_2_400 1e0
 LO BND u_2_401 2e-1
 UP BND u_2_401 1e0
 LO BND u_2_402 2e-1
 UP BND u_2_402 1e0
 LO BND u_2_403 2e-1
 UP BND u_2_403 1e0
 LO BND u_2_404 2e-1
 UP BND u_2_404 1e0
 LO BND u_2_405 2e-1
 UP BND u_2_405 1e0
 LO BND u_2_406 2e-1
 UP BND u_2_406 1e0
 LO BND u_2_407 2e-1
 UP BND u_2_407 1e0
 LO BND u_2_408 2e-1
 UP BND u_2_408 1e0
 LO BND u_2_409 2e-1
 UP BND u_2_409 1e0
 LO BND u_2_410 2e-1
 UP BND u_2_410 1e0
 LO BND u_2_411 2e-1
 UP BND u_2_411 1e0
 LO BND u_2_412 2e-1
 UP BND u_2_412 1e0
 LO BND u_2_413 2e-1
 UP BND u_2_413 1e0
 LO BND u_2_414 2e-1
 UP BND u_2_414 1e0
 LO BND u_2_415 2e-1
 UP BND u_2_415 1e0
 LO BND u_2_416 2e-1
 UP BND u_2_416 1e0
 LO BND u_2_417 2e-1
 UP BND u_2_417 1e0
 LO BND u_2_418 2e-1
 UP BND u_2_418 1e0
 LO BND u_2_419 2e-1
 UP BND u_2_419 1e0
 LO BND u_2_420 2e-1
 UP BND u_2_420 1e0
 LO BND u_2_421 2e-1
 UP BND u_2_421 1e0
 LO BND u_2_422 2e-1
 UP BND u_2_422 1e0
 LO BND u_2_423 2e-1
 UP BND u_2_423 1e0
 LO BND u_2_424 2e-1
 UP BND u_2_424 1e0
 LO BND u_2_425 2e-1
 UP BND u_2_425 1e0
 LO BND u_2_426 2e-1
 UP BND u_2_426 1e0
 LO BND u_2_427 2e-1
 UP BND u_2_427 1e0
 LO BND u_2_428 2e-1
 UP BND u_2_428 1e0
 LO BND u_2_429 2e-1
 UP BND u_2_429 1e0
 LO BND u_2_430 2e-1
 UP BND u_2_430 1e0
 LO BND u_2_431 2e-1
 UP BND u_2_431 1e0
 LO BND u_2_432 2e-1
 UP BND u_2_432 1e0
 LO BND u_2_433 2e-1
 UP BND u_2_433 1e0
 LO BND u_2_434 2e-1
 UP BND u_2_434 1e0
 LO BND u_2_435 2e-1
 UP BND u_2_435 1e0
 LO BND u_2_436 2e-1
 UP BND u_2_436 1e0
 LO BND u_2_437 2e-1
 UP BND u_2_437 1e0
 LO BND u_2_438 2e-1
 UP BND u_2_438 1e0
 LO BND u_2_439 2e-1
 UP BND u_2_439 1e0
 LO BND u_2_440 2e-1
 UP BND u_2_440 1e0
 LO BND u_2_441 2e-1
 UP BND u_2_441 1e0
 LO BND u_2_442 2e-1
 UP BND u_2_442 1e0
 LO BND u_2_443 2e-1
 UP BND u_2_443 1e0
 LO BND u_2_444 2e-1
 UP BND u_2_444 1e0
 LO BND u_2_445 2e-1
 UP BND u_2_445 1e0
 LO BND u_2_446 2e-1
 UP BND u_2_446 1e0
 LO BND u_2_447 2e-1
 UP BND u_2_447 1e0
 LO BND u_2_448 2e-1
 UP BND u_2_448 1e0
 LO BND u_2_449 2e-1
 UP BND u_2_449 1e0
 LO BND u_2_450 2e-1
 UP BND u_2_450 1e0
 LO BND u_2_451 2e-1
 UP BND u_2_451 1e0
 LO BND u_2_452 2e-1
 UP BND u_2_452 1e0
 LO BND u_2_453 2e-1
 UP BND u_2_453 1e0
 LO BND u_2_454 2e-1
 UP BND u_2_454 1e0
 LO BND u_2_455 2e-1
 UP BND u_2_455 1e0
 LO BND u_2_456 2e-1
 UP BND u_2_456 1e0
 LO BND u_2_457 2e-1
 UP BND u_2_457 1e0
 LO BND u_2_458 2e-1
 UP BND u_2_458 1e0
 LO BND u_2_459 2e-1
 UP BND u_2_459 1e0
 FR BND th_2_2
 LO BND da_2_2 -3e3
 UP BND da_2_2 3e3
 FR BND t_2_2
 FR BND th_2_3
 LO BND da_2_3 -3e3
 UP BND da_2_3 3e3
 FR BND t_2_3
 FR BND th_2_4
 LO BND da_2_4 -3e3
 UP BND da_2_4 3e3
 FR BND t_2_4
 FR BND th_2_5
 LO BND da_2_5 -3e3
 UP BND da_2_5 3e3
 FR BND t_2_5
 FR BND th_2_6
 LO BND da_2_6 -3e3
 UP BND da_2_6 3e3
 FR BND t_2_6
 FR BND th_2_7
 LO BND da_2_7 -3e3
 UP BND da_2_7 3e3
 FR BND t_2_7
 FR BND th_2_8
 LO BND da_2_8 -3e3
 UP BND da_2_8 3e3
 FR BND t_2_8
 FR BND th_2_9
 LO BND da_2_9 -3e3
 UP BND da_2_9 3e3
 FR BND t_2_9
 FR BND th_2_10
 LO BND da_2_10 -3e3
 UP BND da_2_10 3e3
 FR BND t_2_10
 FR BND th_2_11
 LO BND da_2_11 -3e3
 UP BND da_2_11 3e3
 FR BND t_2_11
 FR BND th_2_12
 LO BND da_2_12 -3e3
 UP BND da_2_12 3e3
 FR BND t_2_12
 FR BND th_2_13
 LO BND da_2_13 -3e3
 UP BND da_2_13 3e3
 FR BND t_2_13
 FR BND th_2_14
 LO BND da_2_14 -3e3
 UP BND da_2_14 3e3
 FR BND t_2_14
 FR BND th_2_15
 LO BND da_2_15 -3e3
 UP BND da_2_15 3e3
 FR BND t_2_15
 FR BND th_2_16
 LO BND da_2_16 -3e3
 UP BND da_2_16 3e3
 FR BND t_2_16
 FR BND th_2_17
 LO BND da_2_17 -3e3
 UP BND da_2_17 3e3
 FR BND t_2_17
 FR BND th_2_18
 LO BND da_2_18 -3e3
 UP BND da_2_18 3e3
 FR BND t_2_18
 FR BND th_2_19
 LO BND da_2_19 -3e3
 UP BND da_2_19 3e3
 FR BND t_2_19
 FR BND th_2_20
 LO BND da_2_20 -3e3
 UP BND da_2_20 3e3
 FR BND t_2_20
 FR BND th_2_21
 LO BND da_2_21 -3e3
 UP BND da_2_21 3e3
 FR BND t_2_21
 FR BND th_2_22
 LO BND da_2_22 -3e3
 UP BND da_2_22 3e3
 FR BND t_2_22
 FR BND th_2_23
 LO BND da_2_23 -3e3
 UP BND da_2_23 3e3
 FR BND t_2_23
 FR BND th_2_24
 LO BND da_2_24 -3e3
 UP BND da_2_24 3e3
 FR BND t_2_24
 FR BND th_2_25
 LO BND da_2_25 -3e3
 UP BND da_2_25 3e3
 FR BND t_2_25
 FR BND th_2_26
 LO BND da_2_26 -3e3
 UP BND da_2_26 3e3
 FR BND t_2_26
 FR BND th_2_27
 LO BND da_2_27 -3e3
 UP BND da_2_27 3e3
 FR BND t_2_27
 FR BND th_2_28
 LO BND da_2_28 -3e3
 UP BND da_2_28 3e3
 FR BND t_2_28
 FR BND th_2_29
 LO BND da_2_29 -3e3
 UP BND da_2_29 3e3
 FR BND t_2_29
 FR BND th_2_30
 LO BND da_2_30 -3e3
 UP BND da_2_30 3e3
 FR BND t_2_30
 FR BND th_2_31
 LO BND da_2_31 -3e3
 UP BND da_2_31 3e3
 FR BND t_2_31
 FR BND th_2_32
 LO BND da_2_32 -3e3
 UP BND da_2_32 3e3
 FR BND t_2_32
 FR BND th_2_33
 LO BND da_2_33 -3e3
 UP BND da_2_33 3e3
 FR BND t_2_33
 FR BND th_2_34
 LO BND da_2_34 -3e3
 UP BND da_2_34 3e3
 FR BND t_2_34
 FR BND th_2_35
 LO BND da_2_35 -3e3
 UP BND da_2_35 3e3
 FR BND t_2_35
 FR BND th_2_36
 LO BND da_2_36 -3e3
 UP BND da_2_36 3e3
 FR BND t_2_36
 FR BND th_2_37
 LO BND da_2_37 -3e3
 UP BND da_2_37 3e3
 FR BND t_2_37
 FR BND th_2_38
 LO BND da_2_38 -3e3
 UP BND da_2_38 3e3
 FR BND t_2_38
 FR BND th_2_39
 LO BND da_2_39 -3e3
 UP BND da_2_39 3e3
 FR BND t_2_39
 FR BND th_2_40
 LO BND da_2_40 -3e3
 UP BND da_2_40 3e3
 FR BND t_2_40
 FR BND th_2_41
 LO BND da_2_41 -3e3
 UP BND da_2_41 3e3
 FR BND t_2_41
 FR BND th_2_42
 LO BND da_2_42 -3e3
 UP BND da_2_42 3e3
 FR BND t_2_42
 FR BND th_2_43
 LO BND da_2_43 -3e3
 UP BND da_2_43 3e3
 FR BND t_2_43
 FR BND th_2_44
 LO BND da_2_44 -3e3
 UP BND da_2_44 3e3
 FR BND t_2_44
 FR BND th_2_45
 LO BND da_2_45 -3e3
 UP BND da_2_45 3e3
 FR BND t_2_45
 FR BND th_2_46
 LO BND da_2_46 -3e3
 UP BND da_2_46 3e3
 FR BND t_2_46
 FR BND th_2_47
 LO BND da_2_47 -3e3
 UP BND da_2_47 3e3
 FR BND t_2_47
 FR BND th_2_48
 LO BND da_2_48 -3e3
 UP BND da_2_48 3e3
 FR BND t_2_48
 FR BND th_2_49
 LO BND da_2_49 -3e3
 UP BND da_2_49 3e3
 FR BND t_2_49
 FR BND th_2_50
 LO BND da_2_50 -3e3
 UP BND da_2_50 3e3
 FR BND t_2_50
 FR BND th_2_51
 LO BND da_2_51 -3e3
 UP BND da_2_51 3e3
 FR BND t_2_51
 FR BND th_2_52
 LO BND da_2_52 -3e3
 UP BND da_2_52 3e3
 FR BND t_2_52
 FR BND th_2_53
 LO BND da_2_53 -3e3
 UP BND da_2_53 3e3
 FR BND t_2_53
 FR BND th_2_54
 LO BND da_2_54 -3e3
 UP BND da_2_54 3e3
 FR BND t_2_54
 FR BND th_2_55
 LO BND da_2_55 -3e3
 UP BND da_2_55 3e3
 FR BND t_2_55
 FR BND th_2_56
 LO BND da_2_56 -3e3
 UP BND da_2_56 3e3
 FR BND t_2_56
 FR BND th_2_57
 LO BND da_2_57 -3e3
 UP BND da_2_57 3e3
 FR BND t_2_57
 FR BND th_2_58
 LO BND da_2_58 -3e3
 UP BND da_2_58 3e3
 FR BND t_2_58
 FR BND th_2_59
 LO BND da_2_59 -3e3
 UP BND da_2_59 3e3
 FR BND t_2_59
 FR BND th_2_60
 LO BND da_2_60 -3e3
 UP BND da_2_60 3e3
 FR BND t_2_60
 FR BND th_2_61
 LO BND da_2_61 -3e3
 UP BND da_2_61 3e3
 FR BND t_2_61
 FR BND th_2_62
 LO BND da_2_62 -3e3
 UP BND da_2_62 3e3
 FR BND t_2_62
 FR BND th_2_63
 LO BND da_2_63 -3e3
 UP BND da_2_63 3e3
 FR BND t_2_63
 FR BND th_2_64
 LO BND da_2_64 -3e3
 UP BND da_2_64 3e3
 FR BND t_2_64
 FR BND th_2_65
 LO BND da_2_65 -3e3
 UP BND da_2_65 3e3
 FR BND t_2_65
 FR BND th_2_66
 LO BND da_2_66 -3e3
 UP BND da_2_66 3e3
 FR BND t_2_66
 FR BND th_2_67
 LO BND da_2_67 -3e3
 UP BND da_2_67 3e3
 FR BND t_2_67
 FR BND th_2_68
 LO BND da_2_68 -3e3
 UP BND da_2_68 3e3
 FR BND t_2_68
 FR BND th_2_69
 LO BND da_2_69 -3e3
 UP BND da_2_69 3e3
 FR BND t_2_69
 FR BND th_2_70
 LO BND da_2_70 -3e3
 UP BND da_2_70 3e3
 FR BND t_2_70
 FR BND th_2_71
 LO BND da_2_71 -3e3
 UP BND da_2_71 3e3
 FR BND t_2_71
 FR BND th_2_72
 LO BND da_2_72 -3e3
 UP BND da_2_72 3e3
 FR BND t_2_72
 FR BND th_2_73
 LO BND da_2_73 -3e3
 UP BND da_2_73 3e3
 FR BND t_2_73
 FR BND th_2_74
 LO BND da_2_74 -3e3
 UP BND da_2_74 3e3
 FR BND t_2_74
 FR BND th_2_75
 LO BND da_2_75 -3e3
 UP BND da_2_75 3e3
 FR BND t_2_75
 FR BND th_2_76
 LO BND da_2_76 -3e3
 UP BND da_2_76 3e3
 FR BND t_2_76
 FR BND th_2_77
 LO BND da_2_77 -3e3
 UP BND da_2_77 3e3
 FR BND t_2_77
 FR BND th_2_78
 LO BND da_2_78 -3e3
 UP BND da_2_78 3e3
 FR BND t_2_78
 FR BND th_2_79
 LO BND da_2_79 -3e3
 UP BND da_2_79 3e3
 FR BND t_2_79
 FR BND th_2_80
 LO BND da_2_80 -3e3
 UP BND da_2_80 3e3
 FR BND t_2_80
 FR BND th_2_81
 LO BND da_2_81 -3e3
 UP BND da_2_81 3e3
 FR BND t_2_81
 FR BND th_2_82
 LO BND da_2_82 -3e3
 UP BND da_2_82 3e3
 FR BND t_2_82
 FR BND th_2_83
 LO BND da_2_83 -3e3
 UP BND da_2_83 3e3
 FR BND t_2_83
 FR BND th_2_84
 LO BND da_2_84 -3e3
 UP BND da_2_84 3e3
 FR BND t_2_84
 FR BND th_2_85
 LO BND da_2_85 -3e3
 UP BND da_2_85 3e3
 FR BND t_2_85
 FR BND th_2_86
 LO BND da_2_86 -3e3
 UP BND da_2_86 3e3
 FR BND t_2_86
 FR BND th_2_87
 LO BND da_2_87 -3e3
 UP BND da_2_87 3e3
 FR BND t_2_87
 FR BND th_2_88
 LO BND da_2_88 -3e3
 UP BND da_2_88 3e3
 FR BND t_2_88
 FR BND th_2_89
 LO BND da_2_89 -3e3
 UP BND da_2_89 3e3
 FR BND t_2_89
 FR BND th_2_90
 LO BND da_2_90 -3e3
 UP BND da_2_90 3e3
 FR BND t_2_90
 FR BND th_2_91
 LO BND da_2_91 -3e3
 UP BND da_2_91 3e3
 FR BND t_2_91
 FR BND th_2_92
 LO BND da_2_92 -3e3
 UP BND da_2_92 3e3
 FR BND t_2_92
 FR BND th_2_93
 LO BND da_2_93 -3e3
 UP BND da_2_93 3e3
 FR BND t_2_93
 FR BND th_2_94
 LO BND da_2_94 -3e3
 UP BND da_2_94 3e3
 FR BND t_2_94
 FR BND th_2_95
 LO BND da_2_95 -3e3
 UP BND da_2_95 3e3
 FR BND t_2_95
 FR BND th_2_96
 LO BND da_2_96 -3e3
 UP BND da_2_96 3e3
 FR BND t_2_96
 FR BND th_2_97
 LO BND da_2_97 -3e3
 UP BND da_2_97 3e3
 FR BND t_2_97
 FR BND th_2_98
 LO BND da_2_98 -3e3
 UP BND da_2_98 3e3
 FR BND t_2_98
 FR BND th_2_99
 LO BND da_2_99 -3e3
 UP BND da_2_99 3e3
 FR BND t_2_99
 FR BND th_2_100
 LO BND da_2_100 -3e3
 UP BND da_2_100 3e3
 FR BND t_2_100
 FR BND th_2_101
 LO BND da_2_101 -3e3
 UP BND da_2_101 3e3
 FR BND t_2_101
 FR BND th_2_102
 LO BND da_2_102 -3e3
 UP BND da_2_102 3e3
 FR BND t_2_102
 FR BND th_2_103
 LO BND da_2_103 -3e3
 UP BND da_2_103 3e3
 FR BND t_2_103
 FR BND th_2_104
 LO BND da_2_104 -3e3
 UP BND da_2_104 3e3
 FR BND t_2_104
 FR BND th_2_105
 LO BND da_2_105 -3e3
 UP BND da_2_105 3e3
 FR BND t_2_105
 FR BND th_2_106
 LO BND da_2_106 -3e3
 UP BND da_2_106 3e3
 FR BND t_2_106
 FR BND th_2_107
 LO BND da_2_107 -3e3
 UP BND da_2_107 3e3
 FR BND t_2_107
 FR BND th_2_108
 LO BND da_2_108 -3e3
 UP BND da_2_108 3e3
 FR BND t_2_108
 FR BND th_2_109
 LO BND da_2_109 -3e3
 UP BND da_2_109 3e3
 FR BND t_2_109
 FR BND th_2_110
 LO BND da_2_110 -3e3
 UP BND da_2_110 3e3
 FR BND t_2_110
 FR BND th_2_111
 LO BND da_2_111 -3e3
 UP BND da_2_111 3e3
 FR BND t_2_111
 FR BND th_2_112
 LO BND da_2_112 -3e3
 UP BND da_2_112 3e3
 FR BND t_2_112
 FR BND th_2_113
 LO BND da_2_113 -3e3
 UP BND da_2_113 3e3
 FR BND t_2_113
 FR BND th_2_114
 LO BND da_2_114 -3e3
 UP BND da_2_114 3e3
 FR BND t_2_114
 FR BND th_2_115
 LO BND da_2_115 -3e3
 UP BND da_2_115 3e3
 FR BND t_2_115
 FR BND th_2_116
 LO BND da_2_116 -3e3
 UP BND da_2_116 3e3
 FR BND t_2_116
 FR BND th_2_117
 LO BND da_2_117 -3e3
 UP BND da_2_117 3e3
 FR BND t_2_117
 FR BND th_2_118
 LO BND da_2_118 -3e3
 UP BND da_2_118 3e3
 FR BND t_2_118
 FR BND th_2_119
 LO BND da_2_119 -3e3
 UP BND da_2_119 3e3
 FR BND t_2_119
 FR BND th_2_120
 LO BND da_2_120 -3e3
 UP BND da_2_120 3e3
 FR BND t_2_120
 FR BND th_2_121
 LO BND da_2_121 -3e3
 UP BND da_2_121 3e3
 FR BND t_2_121
 FR BND th_2_122
 LO BND da_2_122 -3e3
 UP BND da_2_122 3e3
 FR BND t_2_122
 FR BND th_2_123
 LO BND da_2_123 -3e3
 UP BND da_2_123 3e3
 FR BND t_2_123
 FR BND th_2_124
 LO BND da_2_124 -3e3
 UP BND da_2_124 3e3
 FR BND t_2_124
 FR BND th_2_125
 LO BND da_2_125 -3e3
 UP BND da_2_125 3e3
 FR BND t_2_125
 FR BND th_2_126
 LO BND da_2_126 -3e3
 UP BND da_2_126 3e3
 FR BND t_2_126
 FR BND th_2_127
 LO BND da_2_127 -3e3
 UP BND da_2_127 3e3
 FR BND t_2_127
 FR BND th_2_128
 LO BND da_2_128 -3e3
 UP BND da_2_128 3e3
 FR BND t_2_128
 FR BND th_2_129
 LO BND da_2_129 -3e3
 UP BND da_2_129 3e3
 FR BND t_2_129
 FR BND th_2_130
 LO BND da_2_130 -3e3
 UP BND da_2_130 3e3
 FR BND t_2_130
 FR BND th_2_131
 LO BND da_2_131 -3e3
 UP BND da_2_131 3e3
 FR BND t_2_131
 FR BND th_2_132
 LO BND da_2_132 -3e3
 UP BND da_2_132 3e3
 FR BND t_2_132
 FR BND th_2_133
 LO BND da_2_133 -3e3
 UP BND da_2_133 3e3
 FR BND t_2_133
 FR BND th_2_134
 LO BND da_2_134 -3e3
 UP BND da_2_134 3e3
 FR BND t_2_134
 FR BND th_2_135
 LO BND da_2_135 -3e3
 UP BND da_2_135 3e3
 FR BND t_2_135
 FR BND th_2_136
 LO BND da_2_136 -3e3
 UP BND da_2_136 3e3
 FR BND t_2_136
 FR BND th_2_137
 LO BND da_2_137 -3e3
 UP BND da_2_137 3e3
 FR BND t_2_137
 FR BND th_2_138
 LO BND da_2_138 -3e3
 UP BND da_2_138 3e3
 FR BND t_2_138
 FR BND th_2_139
 LO BND da_2_139 -3e3
 UP BND da_2_139 3e3
 FR BND t_2_139
 FR BND th_2_140
 LO BND da_2_140 -3e3
 UP BND da_2_140 3e3
 FR BND t_2_140
 FR BND th_2_141
 LO BND da_2_141 -3e3
 UP BND da_2_141 3e3
 FR BND t_2_141
 FR BND th_2_142
 LO BND da_2_142 -3e3
 UP BND da_2_142 3e3
 FR BND t_2_142
 FR BND th_2_143
 LO BND da_2_143 -3e3
 UP BND da_2_143 3e3
 FR BND t_2_143
 FR BND th_2_144
 LO BND da_2_144 -3e3
 UP BND da_2_144 3e3
 FR BND t_2_144
 FR BND th_2_145
 LO BND da_2_145 -3e3
 UP BND da_2_145 3e3
 FR BND t_2_145
 FR BND th_2_146
 LO BND da_2_146 -3e3
 UP BND da_2_146 3e3
 FR BND t_2_146
 FR BND th_2_147
 LO BND da_2_147 -3e3
 UP BND da_2_147 3e3
 FR BND t_2_147
 FR BND th_2_148
 LO BND da_2_148 -3e3
 UP BND da_2_148 3e3
 FR BND t_2_148
 FR BND th_2_149
 LO BND da_2_149 -3e3
 UP BND da_2_149 3e3
 FR BND t_2_149
 FR BND th_2_150
 LO BND da_2_150 -3e3
 UP BND da_2_150 3e3
 FR BND t_2_150
 FR BND th_2_151
 LO BND da_2_151 -3e3
 UP BND da_2_151 3e3
 FR BND t_2_151
 FR BND th_2_152
 LO BND da_2_152 -3e3
 UP BND da_2_152 3e3
 FR BND t_2_152
 FR BND th_2_153
 LO BND da_2_153 -3e3
 UP BND da_2_153 3e3
 FR BND t_2_153
 FR BND th_2_154
 LO BND da_2_154 -3e3
 UP BND da_2_154 3e3
 FR BND t_2_154
 FR BND th_2_155
 LO BND da_2_155 -3e3
 UP BND da_2_155 3e3
 FR BND t_2_155
 FR BND th_2_156
 LO BND da_2_156 -3e3
 UP BND da_2_156 3e3
 FR BND t_2_156
 FR BND th_2_157
 LO BND da_2_157 -3e3
 UP BND da_2_157 3e3
 FR BND t_2_157
 FR BND th_2_158
 LO BND da_2_158 -3e3
 UP BND da_2_158 3e3
 FR BND t_2_158
 FR BND th_2_159
 LO BND da_2_159 -3e3
 UP BND da_2_159 3e3
 FR BND t_2_159
 FR BND th_2_160
 LO BND da_2_160 -3e3
 UP BND da_2_160 3e3
 FR BND t_2_160
 FR BND th_2_161
 LO BND da_2_161 -3e3
 UP BND da_2_161 3e3
 FR BND t_2_161
 FR BND th_2_162
 LO BND da_2_162 -3e3
 UP BND da_2_162 3e3
 FR BND t_2_162
 FR BND th_2_163
 LO BND da_2_163 -3e3
 UP BND da_2_163 3e3
 FR BND t_2_163
 FR BND th_2_164
 LO BND da_2_164 -3e3
 UP BND da_2_164 3e3
 FR BND t_2_164
 FR BND th_2_165
 LO BND da_2_165 -3e3
 UP BND da_2_165 3e3
 FR BND t_2_165
 FR BND th_2_166
 LO BND da_2_166 -3e3
 UP BND da_2_166 3e3
 FR BND t_2_166
 FR BND th_2_167
 LO BND da_2_167 -3e3
 UP BND da_2_167 3e3
 FR BND t_2_167
 FR BND th_2_168
 LO BND da_2_168 -3e3
 UP BND da_2_168 3e3
 FR BND t_2_168
 FR BND th_2_169
 LO BND da_2_169 -3e3
 UP BND da_2_169 3e3
 FR BND t_2_169
 FR BND th_2_170
 LO BND da_2_170 -3e3
 UP BND da_2_170 3e3
 FR BND t_2_170
 FR BND th_2_171
 LO BND da_2_171 -3e3
 UP BND da_2_171 3e3
 FR BND t_2_171
 FR BND th_2_172
 LO BND da_2_172 -3e3
 UP BND da_2_172 3e3
 FR BND t_2_172
 FR BND th_2_173
 LO BND da_2_173 -3e3
 UP BND da_2_173 3e3
 FR BND t_2_173
 FR BND th_2_174
 LO BND da_2_174 -3e3
 UP BND da_2_174 3e3
 FR BND t_2_174
 FR BND th_2_175
 LO BND da_2_175 -3e3
 UP BND da_2_175 3e3
 FR BND t_2_175
 FR BND th_2_176
 LO BND da_2_176 -3e3
 UP BND da_2_176 3e3
 FR BND t_2_176
 FR BND th_2_177
 LO BND da_2_177 -3e3
 UP BND da_2_177 3e3
 FR BND t_2_177
 FR BND th_2_178
 LO BND da_2_178 -3e3
 UP BND da_2_178 3e3
 FR BND t_2_178
 FR BND th_2_179
 LO BND da_2_179 -3e3
 UP BND da_2_179 3e3
 FR BND t_2_179
 FR BND th_2_180
 LO BND da_2_180 -3e3
 UP BND da_2_180 3e3
 FR BND t_2_180
 FR BND th_2_181
 LO BND da_2_181 -3e3
 UP BND da_2_181 3e3
 FR BND t_2_181
 FR BND th_2_182
 LO BND da_2_182 -3e3
 UP BND da_2_182 3e3
 FR BND t_2_182
 FR BND th_2_183
 LO BND da_2_183 -3e3
 UP BND da_2_183 3e3
 FR BND t_2_183
 FR BND th_2_184
 LO BND da_2_184 -3e3
 UP BND da_2_184 3e3
 FR BND t_2_184
 FR BND th_2_185
 LO BND da_2_185 -3e3
 UP BND da_2_185 3e3
 FR BND t_2_185
 FR BND th_2_186
 LO BND da_2_186 -3e3
 UP BND da_2_186 3e3
 FR BND t_2_186
 FR BND th_2_187
 LO BND da_2_187 -3e3
 UP BND da_2_187 3e3
 FR BND t_2_187
 FR BND th_2_188
 LO BND da_2_188 -3e3
 UP BND da_2_188 3e3
 FR BND t_2_188
 FR BND th_2_189
 LO BND da_2_189 -3e3
 UP BND da_2_189 3e3
 FR BND t_2_189
 FR BND th_2_190
 LO BND da_2_190 -3e3
 UP BND da_2_190 3e3
 FR BND t_2_190
 FR BND th_2_191
 LO BND da_2_191 -3e3
 UP BND da_2_191 3e3
 FR BND t_2_191
 FR BND th_2_192
 LO BND da_2_192 -3e3
 UP BND da_2_192 3e3
 FR BND t_2_192
 FR BND th_2_193
 LO BND da_2_193 -3e3
 UP BND da_2_193 3e3
 FR BND t_2_193
 FR BND th_2_194
 LO BND da_2_194 -3e3
 UP BND da_2_194 3e3
 FR BND t_2_194
 FR BND th_2_195
 LO BND da_2_195 -3e3
 UP BND da_2_195 3e3
 FR BND t_2_195
 FR BND th_2_196
 LO BND da_2_196 -3e3
 UP BND da_2_196 3e3
 FR BND t_2_196
 FR BND th_2_197
 LO BND da_2_197 -3e3
 UP BND da_2_197 3e3
 FR BND t_2_197
 FR BND th_2_198
 LO BND da_2_198 -3e3
 UP BND da_2_198 3e3
 FR BND t_2_198
 FR BND th_2_199
 LO BND da_2_199 -3e3
 UP BND da_2_199 3e3
 FR BND t_2_199
 FR BND th_2_200
 LO BND da_2_200 -3e3
 UP BND da_2_200 3e3
 FR BND t_2_200
 FR BND th_2_201
 LO BND da_2_201 -3e3
 UP BND da_2_201 3e3
 FR BND t_2_201
 FR BND th_2_202
 LO BND da_2_202 -3e3
 UP BND da_2_202 3e3
 FR BND t_2_202
 FR BND th_2_203
 LO BND da_2_203 -3e3
 UP BND da_2_203 3e3
 FR BND t_2_203
 FR BND th_2_204
 LO BND da_2_204 -3e3
 UP BND da_2_204 3e3
 FR BND t_2_204
 FR BND th_2_205
 LO BND da_2_205 -3e3
 UP BND da_2_205 3e3
 FR BND t_2_205
 FR BND th_2_206
 LO BND da_2_206 -3e3
 UP BND da_2_206 3e3
 FR BND t_2_206
 FR BND th_2_207
 LO BND da_2_207 -3e3
 UP BND da_2_207 3e3
 FR BND t_2_207
 FR BND th_2_208
 LO BND da_2_208 -3e3
 UP BND da_2_208 3e3
 FR BND t_2_208
 FR BND th_2_209
 LO BND da_2_209 -3e3
 UP BND da_2_209 3e3
 FR BND t_2_209
 FR BND th_2_210
 LO BND da_2_210 -3e3
 UP BND da_2_210 3e3
 FR BND t_2_210
 FR BND th_2_211
 LO BND da_2_211 -3e3
 UP BND da_2_211 3e3
 FR BND t_2_211
 FR BND th_2_212
 LO BND da_2_212 -3e3
 UP BND da_2_212 3e3
 FR BND t_2_212
 FR BND th_2_213
 LO BND da_2_213 -3e3
 UP BND da_2_213 3e3
 FR BND t_2_213
 FR BND th_2_214
 LO BND da_2_214 -3e3
 UP BND da_2_214 3e3
 FR BND t_2_214
 FR BND th_2_215
 LO BND da_2_215 -3e3
 UP BND da_2_215 3e3
 FR BND t_2_215
 FR BND th_2_216
 LO BND da_2_216 -3e3
 UP BND da_2_216 3e3
 FR BND t_2_216
 FR BND th_2_217
 LO BND da_2_217 -3e3
 UP BND da_2_217 3e3
 FR BND t_2_217
 FR BND th_2_218
 LO BND da_2_218 -3e3
 UP BND da_2_218 3e3
 FR BND t_2_218
 FR BND th_2_219
 LO BND da_2_219 -3e3
 UP BND da_2_219 3e3
 FR BND t_2_219
 FR BND th_2_220
 LO BND da_2_220 -3e3
 UP BND da_2_220 3e3
 FR BND t_2_220
 FR BND th_2_221
 LO BND da_2_221 -3e3
 UP BND da_2_221 3e3
 FR BND t_2_221
 FR BND th_2_222
 LO BND da_2_222 -3e3
 UP BND da_2_222 3e3
 FR BND t_2_222
 FR BND th_2_223
 LO BND da_2_223 -3e3
 UP BND da_2_223 3e3
 FR BND t_2_223
 FR BND th_2_224
 LO BND da_2_224 -3e3
 UP BND da_2_224 3e3
 FR BND t_2_224
 FR BND th_2_225
 LO BND da_2_225 -3e3
 UP BND da_2_225 3e3
 FR BND t_2_225
 FR BND th_2_226
 LO BND da_2_226 -3e3
 UP BND da_2_226 3e3
 FR BND t_2_226
 FR BND th_2_227
 LO BND da_2_227 -3e3
 UP BND da_2_227 3e3
 FR BND t_2_227
 FR BND th_2_228
 LO BND da_2_228 -3e3
 UP BND da_2_228 3e3
 FR BND t_2_228
 FR BND th_2_229
 LO BND da_2_229 -3e3
 UP BND da_2_229 3e3
 FR BND t_2_229
 FR BND th_2_230
 LO BND da_2_230 -3e3
 UP BND da_2_230 3e3
 FR BND t_2_230
 FR BND th_2_231
 LO BND da_2_231 -3e3
 UP BND da_2_231 3e3
 FR BND t_2_231
 FR BND th_2_232
 LO BND da_2_232 -3e3
 UP BND da_2_232 3e3
 FR BND t_2_232
 FR BND th_2_233
 LO BND da_2_233 -3e3
 UP BND da_2_233 3e3
 FR BND t_2_233
 FR BND th_2_234
 LO BND da_2_234 -3e3
 UP BND da_2_234 3e3
 FR BND t_2_234
 FR BND th_2_235
 LO BND da_2_235 -3e3
 UP BND da_2_235 3e3
 FR BND t_2_235
 FR BND th_2_236
 LO BND da_2_236 -3e3
 UP BND da_2_236 3e3
 FR BND t_2_236
 FR BND th_2_237
 LO BND da_2_237 -3e3
 UP BND da_2_237 3e3
 FR BND t_2_237
 FR BND th_2_238
 LO BND da_2_238 -3e3
 UP BND da_2_238 3e3
 FR BND t_2_238
 FR BND th_2_239
 LO BND da_2_239 -3e3
 UP BND da_2_239 3e3
 FR BND t_2_239
 FR BND th_2_240
 LO BND da_2_240 -3e3
 UP BND da_2_240 3e3
 FR BND t_2_240
 FR BND th_2_241
 LO BND da_2_241 -3e3
 UP BND da_2_241 3e3
 FR BND t_2_241
 FR BND th_2_242
 LO BND da_2_242 -3e3
 UP BND da_2_242 3e3
 FR BND t_2_242
 FR BND th_2_243
 LO BND da_2_243 -3e3
 UP BND da_2_243 3e3
 FR BND t_2_243
 FR BND th_2_244
 LO BND da_2_244 -3e3
 UP BND da_2_244 3e3
 FR BND t_2_244
 FR BND th_2_245
 LO BND da_2_245 -3e3
 UP BND da_2_245 3e3
 FR BND t_2_245
 FR BND th_2_246
 LO BND da_2_246 -3e3
 UP BND da_2_246 3e3
 FR BND t_2_246
 FR BND th_2_247
 LO BND da_2_247 -3e3
 UP BND da_2_247 3e3
 FR BND t_2_247
 FR BND th_2_248
 LO BND da_2_248 -3e3
 UP BND da_2_248 3e3
 FR BND t_2_248
 FR BND th_2_249
 LO BND da_2_249 -3e3
 UP BND da_2_249 3e3
 FR BND t_2_249
 FR BND th_2_250
 LO BND da_2_250 -3e3
 UP BND da_2_250 3e3
 FR BND t_2_250
 FR BND th_2_251
 LO BND da_2_251 -3e3
 UP BND da_2_251 3e3
 FR BND t_2_251
 FR BND th_2_252
 LO BND da_2_252 -3e3
 UP BND da_2_252 3e3
 FR BND t_2_252
 FR BND th_2_253
 LO BND da_2_253 -3e3
 UP BND da_2_253 3e3
 FR BND t_2_253
 FR BND th_2_254
 LO BND da_2_254 -3e3
 UP BND da_2_254 3e3
 FR BND t_2_254
 FR BND th_2_255
 LO BND da_2_255 -3e3
 UP BND da_2_255 3e3
 FR BND t_2_255
 FR BND th_2_256
 LO BND da_2_256 -3e3
 UP BND da_2_256 3e3
 FR BND t_2_256
 FR BND th_2_257
 LO BND da_2_257 -3e3
 UP BND da_2_257 3e3
 FR BND t_2_257
 FR BND th_2_258
 LO BND da_2_258 -3e3
 UP BND da_2_258 3e3
 FR BND t_2_258
 FR BND th_2_259
 LO BND da_2_259 -3e3
 UP BND da_2_259 3e3
 FR BND t_2_259
 FR BND th_2_260
 LO BND da_2_260 -3e3
 UP BND da_2_260 3e3
 FR BND t_2_260
 FR BND th_2_261
 LO BND da_2_261 -3e3
 UP BND da_2_261 3e3
 FR BND t_2_261
 FR BND th_2_262
 LO BND da_2_262 -3e3
 UP BND da_2_262 3e3
 FR BND t_2_262
 FR BND th_2_263
 LO BND da_2_263 -3e3
 UP BND da_2_263 3e3
 FR BND t_2_263
 FR BND th_2_264
 LO BND da_2_264 -3e3
 UP BND da_2_264 3e3
 FR BND t_2_264
 FR BND th_2_265
 LO BND da_2_265 -3e3
 UP BND da_2_265 3e3
 FR BND t_2_265
 FR BND th_2_266
 LO BND da_2_266 -3e3
 UP BND da_2_266 3e3
 FR BND t_2_266
 FR BND th_2_267
 LO BND da_2_267 -3e3
 UP BND da_2_267 3e3
 FR BND t_2_267
 FR BND th_2_268
 LO BND da_2_268 -3e3
 UP BND da_2_268 3e3
 FR BND t_2_268
 FR BND th_2_269
 LO BND da_2_269 -3e3
 UP BND da_2_269 3e3
 FR BND t_2_269
 FR BND th_2_270
 LO BND da_2_270 -3e3
 UP BND da_2_270 3e3
 FR BND t_2_270
 FR BND th_2_271
 LO BND da_2_271 -3e3
 UP BND da_2_271 3e3
 FR BND t_2_271
 FR BND th_2_272
 LO BND da_2_272 -3e3
 UP BND da_2_272 3e3
 FR BND t_2_272
 FR BND th_2_273
 LO BND da_2_273 -3e3
 UP BND da_2_273 3e3
 FR BND t_2_273
 FR BND th_2_274
 LO BND da_2_274 -3e3
 UP BND da_2_274 3e3
 FR BND t_2_274
 FR BND th_2_275
 LO BND da_2_275 -3e3
 UP BND da_2_275 3e3
 FR BND t_2_275
 FR BND th_2_276
 LO BND da_2_276 -3e3
 UP BND da_2_276 3e3
 FR BND t_2_276
 FR BND th_2_277
 LO BND da_2_277 -3e3
 UP BND da_2_277 3e3
 FR BND t_2_277
 FR BND th_2_278
 LO BND da_2_278 -3e3
 UP BND da_2_278 3e3
 FR BND t_2_278
 FR BND th_2_279
 LO BND da_2_279 -3e3
 UP BND da_2_279 3e3
 FR BND t_2_279
 FR BND th_2_280
 LO BND da_2_280 -3e3
 UP BND da_2_280 3e3
 FR BND t_2_280
 FR BND th_2_281
 LO BND da_2_281 -3e3
 UP BND da_2_281 3e3
 FR BND t_2_281
 FR BND th_2_282
 LO BND da_2_282 -3e3
 UP BND da_2_282 3e3
 FR BND t_2_282
 FR BND th_2_283
 LO BND da_2_283 -3e3
 UP BND da_2_283 3e3
 FR BND t_2_283
 FR BND th_2_284
 LO BND da_2_284 -3e3
 UP BND da_2_284 3e3
 FR BND t_2_284
 FR BND th_2_285
 LO BND da_2_285 -3e3
 UP BND da_2_285 3e3
 FR BND t_2_285
 FR BND th_2_286
 LO BND da_2_286 -3e3
 UP BND da_2_286 3e3
 FR BND t_2_286
 FR BND th_2_287
 LO BND da_2_287 -3e3
 UP BND da_2_287 3e3
 FR BND t_2_287
 FR BND th_2_288
 LO BND da_2_288 -3e3
 UP BND da_2_288 3e3
 FR BND t_2_288
 FR BND th_2_289
 LO BND da_2_289 -3e3
 UP BND da_2_289 3e3
 FR BND t_2_289
 FR BND th_2_290
 LO BND da_2_290 -3e3
 UP BND da_2_290 3e3
 FR BND t_2_290
 FR BND th_2_291
 LO BND da_2_291 -3e3
 UP BND da_2_291 3e3
 FR BND t_2_291
 FR BND th_2_292
 LO BND da_2_292 -3e3
 UP BND da_2_292 3e3
 FR BND t_2_292
 FR BND th_2_293
 LO BND da_2_293 -3e3
 UP BND da_2_293 3e3
 FR BND t_2_293
 FR BND th_2_294
 LO BND da_2_294 -3e3
 UP BND da_2_294 3e3
 FR BND t_2_294
 FR BND th_2_295
 LO BND da_2_295 -3e3
 UP BND da_2_295 3e3
 FR BND t_2_295
 FR BND th_2_296
 LO BND da_2_296 -3e3
 UP BND da_2_296 3e3
 FR BND t_2_296
 FR BND th_2_297
 LO BND da_2_297 -3e3
 UP BND da_2_297 3e3
 FR BND t_2_297
 FR BND th_2_298
 LO BND da_2_298 -3e3
 UP BND da_2_298 3e3
 FR BND t_2_298
 FR BND th_2_299
 LO BND da_2_299 -3e3
 UP BND da_2_299 3e3
 FR BND t_2_299
 FR BND th_2_300
 LO BND da_2_300 -3e3
 UP BND da_2_300 3e3
 FR BND t_2_300
 FR BND th_2_301
 LO BND da_2_301 -3e3
 UP BND da_2_301 3e3
 FR BND t_2_301
 FR BND th_2_302
 LO BND da_2_302 -3e3
 UP BND da_2_302 3e3
 FR BND t_2_302
 FR BND th_2_303
 LO BND da_2_303 -3e3
 UP BND da_2_303 3e3
 FR BND t_2_303
 FR BND th_2_304
 LO BND da_2_304 -3e3
 UP BND da_2_304 3e3
 FR BND t_2_304
 FR BND th_2_305
 LO BND da_2_305 -3e3
 UP BND da_2_305 3e3
 FR BND t_2_305
 FR BND th_2_306
 LO BND da_2_306 -3e3
 UP BND da_2_306 3e3
 FR BND t_2_306
 FR BND th_2_307
 LO BND da_2_307 -3e3
 UP BND da_2_307 3e3
 FR BND t_2_307
 FR BND th_2_308
 LO BND da_2_308 -3e3
 UP BND da_2_308 3e3
 FR BND t_2_308
 FR BND th_2_309
 LO BND da_2_309 -3e3
 UP BND da_2_309 3e3
 FR BND t_2_309
 FR BND th_2_310
 LO BND da_2_310 -3e3
 UP BND da_2_310 3e3
 FR BND t_2_310
 FR BND th_2_311
 LO BND da_2_311 -3e3
 UP BND da_2_311 3e3
 FR BND t_2_311
 FR BND th_2_312
 LO BND da_2_312 -3e3
 UP BND da_2_312 3e3
 FR BND t_2_312
 FR BND th_2_313
 LO BND da_2_313 -3e3
 UP BND da_2_313 3e3
 FR BND t_2_313
 FR BND th_2_314
 LO BND da_2_314 -3e3
 UP BND da_2_314 3e3
 FR BND t_2_314
 FR BND th_2_315
 LO BND da_2_315 -3e3
 UP BND da_2_315 3e3
 FR BND t_2_315
 FR BND th_2_316
 LO BND da_2_316 -3e3
 UP BND da_2_316 3e3
 FR BND t_2_316
 FR BND th_2_317
 LO BND da_2_317 -3e3
 UP BND da_2_317 3e3
 FR BND t_2_317
 FR BND th_2_318
 LO BND da_2_318 -3e3
 UP BND da_2_318 3e3
 FR BND t_2_318
 FR BND th_2_319
 LO BND da_2_319 -3e3
 UP BND da_2_319 3e3
 FR BND t_2_319
 FR BND th_2_320
 LO BND da_2_320 -3e3
 UP BND da_2_320 3e3
 FR BND t_2_320
 FR BND th_2_321
 LO BND da_2_321 -3e3
 UP BND da_2_321 3e3
 FR BND t_2_321
 FR BND th_2_322
 LO BND da_2_322 -3e3
 UP BND da_2_322 3e3
 FR BND t_2_322
 FR BND th_2_323
 LO BND da_2_323 -3e3
 UP BND da_2_323 3e3
 FR BND t_2_323
 FR BND th_2_324
 LO BND da_2_324 -3e3
 UP BND da_2_324 3e3
 FR BND t_2_324
 FR BND th_2_325
 LO BND da_2_325 -3e3
 UP BND da_2_325 3e3
 FR BND t_2_325
 FR BND th_2_326
 LO BND da_2_326 -3e3
 UP BND da_2_326 3e3
 FR BND t_2_326
 FR BND th_2_327
 LO BND da_2_327 -3e3
 UP BND da_2_327 3e3
 FR BND t_2_327
 FR BND th_2_328
 LO BND da_2_328 -3e3
 UP BND da_2_328 3e3
 FR BND t_2_328
 FR BND th_2_329
 LO BND da_2_329 -3e3
 UP BND da_2_329 3e3
 FR BND t_2_329
 FR BND th_2_330
 LO BND da_2_330 -3e3
 UP BND da_2_330 3e3
 FR BND t_2_330
 FR BND th_2_331
 LO BND da_2_331 -3e3
 UP BND da_2_331 3e3
 FR BND t_2_331
 FR BND th_2_332
 LO BND da_2_332 -3e3
 UP BND da_2_332 3e3
 FR BND t_2_332
 FR BND th_2_333
 LO BND da_2_333 -3e3
 UP BND da_2_333 3e3
 FR BND t_2_333
 FR BND th_2_334
 LO BND da_2_334 -3e3
 UP BND da_2_334 3e3
 FR BND t_2_334
 FR BND th_2_335
 LO BND da_2_335 -3e3
 UP BND da_2_335 3e3
 FR BND t_2_335
 FR BND th_2_336
 LO BND da_2_336 -3e3
 UP BND da_2_336 3e3
 FR BND t_2_336
 FR BND th_2_337
 LO BND da_2_337 -3e3
 UP BND da_2_337 3e3
 FR BND t_2_337
 FR BND th_2_338
 LO BND da_2_338 -3e3
 UP BND da_2_338 3e3
 FR BND t_2_338
 FR BND th_2_339
 LO BND da_2_339 -3e3
 UP BND da_2_339 3e3
 FR BND t_2_339
 FR BND th_2_340
 LO BND da_2_340 -3e3
 UP BND da_2_340 3e3
 FR BND t_2_340
 FR BND th_2_341
 LO BND da_2_341 -3e3
 UP BND da_2_341 3e3
 FR BND t_2_341
 FR BND th_2_342
 LO BND da_2_342 -3e3
 UP BND da_2_342 3e3
 FR BND t_2_342
 FR BND th_2_343
 LO BND da_2_343 -3e3
 UP BND da_2_343 3e3
 FR BND t_2_343
 FR BND th_2_344
 LO BND da_2_344 -3e3
 UP BND da_2_344 3e3
 FR BND t_2_344
 FR BND th_2_345
 LO BND da_2_345 -3e3
 UP BND da_2_345 3e3
 FR BND t_2_345
 FR BND th_2_346
 LO BND da_2_346 -3e3
 UP BND da_2_346 3e3
 FR BND t_2_346
 FR BND th_2_347
 LO BND da_2_347 -3e3
 UP BND da_2_347 3e3
 FR BND t_2_347
 FR BND th_2_348
 LO BND da_2_348 -3e3
 UP BND da_2_348 3e3
 FR BND t_2_348
 FR BND th_2_349
 LO BND da_2_349 -3e3
 UP BND da_2_349 3e3
 FR BND t_2_349
 FR BND th_2_350
 LO BND da_2_350 -3e3
 UP BND da_2_350 3e3
 FR BND t_2_350
 FR BND th_2_351
 LO BND da_2_351 -3e3
 UP BND da_2_351 3e3
 FR BND t_2_351
 FR BND th_2_352
 LO BND da_2_352 -3e3
 UP BND da_2_352 3e3
 FR BND t_2_352
 FR BND th_2_353
 LO BND da_2_353 -3e3
 UP BND da_2_353 3e3
 FR BND t_2_353
 FR BND th_2_354
 LO BND da_2_354 -3e3
 UP BND da_2_354 3e3
 FR BND t_2_354
 FR BND th_2_355
 LO BND da_2_355 -3e3
 UP BND da_2_355 3e3
 FR BND t_2_355
 FR BND th_2_356
 LO BND da_2_356 -3e3
 UP BND da_2_356 3e3
 FR BND t_2_356
 FR BND th_2_357
 LO BND da_2_357 -3e3
 UP BND da_2_357 3e3
 FR BND t_2_357
 FR BND th_2_358
 LO BND da_2_358 -3e3
 UP BND da_2_358 3e3
 FR BND t_2_358
 FR BND th_2_359
 LO BND da_2_359 -3e3
 UP BND da_2_359 3e3
 FR BND t_2_359
 FR BND th_2_360
 LO BND da_2_360 -3e3
 UP BND da_2_360 3e3
 FR BND t_2_360
 FR BND th_2_361
 LO BND da_2_361 -3e3
 UP BND da_2_361 3e3
 FR BND t_2_361
 FR BND th_2_362
 LO BND da_2_362 -3e3
 UP BND da_2_362 3e3
 FR BND t_2_362
 FR BND th_2_363
 LO BND da_2_363 -3e3
 UP BND da_2_363 3e3
 FR BND t_2_363
 FR BND th_2_364
 LO BND da_2_364 -3e3
 UP BND da_2_364 3e3
 FR BND t_2_364
 FR BND th_2_365
 LO BND da_2_365 -3e3
 UP BND da_2_365 3e3
 FR BND t_2_365
 FR BND th_2_366
 LO BND da_2_366 -3e3
 UP BND da_2_366 3e3
 FR BND t_2_366
 FR BND th_2_367
 LO BND da_2_367 -3e3
 UP BND da_2_367 3e3
 FR BND t_2_367
 FR BND th_2_368
 LO BND da_2_368 -3e3
 UP BND da_2_368 3e3
 FR BND t_2_368
 FR BND th_2_369
 LO BND da_2_369 -3e3
 UP BND da_2_369 3e3
 FR BND t_2_369
 FR BND th_2_370
 LO BND da_2_370 -3e3
 UP BND da_2_370 3e3
 FR BND t_2_370
 FR BND th_2_371
 LO BND da_2_371 -3e3
 UP BND da_2_371 3e3
 FR BND t_2_371
 FR BND th_2_372
 LO BND da_2_372 -3e3
 UP BND da_2_372 3e3
 FR BND t_2_372
 FR BND th_2_373
 LO BND da_2_373 -3e3
 UP BND da_2_373 3e3
 FR BND t_2_373
 FR BND th_2_374
 LO BND da_2_374 -3e3
 UP BND da_2_374 3e3
 FR BND t_2_374
 FR BND th_2_375
 LO BND da_2_375 -3e3
 UP BND da_2_375 3e3
 FR BND t_2_375
 FR BND th_2_376
 LO BND da_2_376 -3e3
 UP BND da_2_376 3e3
 FR BND t_2_376
 FR BND th_2_377
 LO BND da_2_377 -3e3
 UP BND da_2_377 3e3
 FR BND t_2_377
 FR BND th_2_378
 LO BND da_2_378 -3e3
 UP BND da_2_378 3e3
 FR BND t_2_378
 FR BND th_2_379
 LO BND da_2_379 -3e3
 UP BND da_2_379 3e3
 FR BND t_2_379
 FR BND th_2_380
 LO BND da_2_380 -3e3
 UP BND da_2_380 3e3
 FR BND t_2_380
 FR BND th_2_381
 LO BND da_2_381 -3e3
 UP BND da_2_381 3e3
 FR BND t_2_381
 FR BND th_2_382
 LO BND da_2_382 -3e3
 UP BND da_2_382 3e3
 FR BND t_2_382
 FR BND th_2_383
 LO BND da_2_383 -3e3
 UP BND da_2_383 3e3
 FR BND t_2_383
 FR BND th_2_384
 LO BND da_2_384 -3e3
 UP BND da_2_384 3e3
 FR BND t_2_384
 FR BND th_2_385
 LO BND da_2_385 -3e3
 UP BND da_2_385 3e3
 FR BND t_2_385
 FR BND th_2_386
 LO BND da_2_386 -3e3
 UP BND da_2_386 3e3
 FR BND t_2_386
 FR BND th_2_387
 LO BND da_2_387 -3e3
 UP BND da_2_387 3e3
 FR BND t_2_387
 FR BND th_2_388
 LO BND da_2_388 -3e3
 UP BND da_2_388 3e3
 FR BND t_2_388
 FR BND th_2_389
 LO BND da_2_389 -3e3
 UP BND da_2_389 3e3
 FR BND t_2_389
 FR BND th_2_390
 LO BND da_2_390 -3e3
 UP BND da_2_390 3e3
 FR BND t_2_390
 FR BND th_2_391
 LO BND da_2_391 -3e3
 UP BND da_2_391 3e3
 FR BND t_2_391
 FR BND th_2_392
 LO BND da_2_392 -3e3
 UP BND da_2_392 3e3
 FR BND t_2_392
 FR BND th_2_393
 LO BND da_2_393 -3e3
 UP BND da_2_393 3e3
 FR BND t_2_393
 FR BND th_2_394
 LO BND da_2_394 -3e3
 UP BND da_2_394 3e3
 FR BND t_2_394
 FR BND th_2_395
 LO BND da_2_395 -3e3
 UP BND da_2_395 3e3
 FR BND t_2_395
 FR BND th_2_396
 LO BND da_2_396 -3e3
 UP BND da_2_396 3e3
 FR BND t_2_396
 FR BND th_2_397
 LO BND da_2_397 -3e3
 UP BND da_2_397 3e3
 FR BND t_2_397
 FR BND th_2_398
 LO BND da_2_398 -3e3
 UP BND da_2_398 3e3
 FR BND t_2_398
 FR BND th_2_399
 LO BND da_2_399 -3e3
 UP BND da_2_399 3e3
 FR BND t_2_399
 FR BND th_2_400
 LO BND da_2_400 -3e3
 UP BND da_2_400 3e3
 FR BND t_2_400
 FR BND th_2_401
 LO BND da_2_401 -3e3
 UP BND da_2_401 3e3
 FR BND t_2_401
 FR BND th_2_402
 LO BND da_2_402 -3e3
 UP BND da_2_402 3e3
 FR BND t_2_402
 FR BND th_2_403
 LO BND da_2_403 -3e3
 UP BND da_2_403 3e3
 FR BND t_2_403
 FR BND th_2_404
 LO BND da_2_404 -3e3
 UP BND da_2_404 3e3
 FR BND t_2_404
 FR BND th_2_405
 LO BND da_2_405 -3e3
 UP BND da_2_405 3e3
 FR BND t_2_405
 FR BND th_2_406
 LO BND da_2_406 -3e3
 UP BND da_2_406 3e3
 FR BND t_2_406
 FR BND th_2_407
 LO BND da_2_407 -3e3
 UP BND da_2_407 3e3
 FR BND t_2_407
 FR BND th_2_408
 LO BND da_2_408 -3e3
 UP BND da_2_408 3e3
 FR BND t_2_408
 FR BND th_2_409
 LO BND da_2_409 -3e3
 UP BND da_2_409 3e3
 FR BND t_2_409
 FR BND th_2_410
 LO BND da_2_410 -3e3
 UP BND da_2_410 3e3
 FR BND t_2_410
 FR BND th_2_411
 LO BND da_2_411 -3e3
 UP BND da_2_411 3e3
 FR BND t_2_411
 FR BND th_2_412
 LO BND da_2_412 -3e3
 UP BND da_2_412 3e3
 FR BND t_2_412
 FR BND th_2_413
 LO BND da_2_413 -3e3
 UP BND da_2_413 3e3
 FR BND t_2_413
 FR BND th_2_414
 LO BND da_2_414 -3e3
 UP BND da_2_414 3e3
 FR BND t_2_414
 FR BND th_2_415
 LO BND da_2_415 -3e3
 UP BND da_2_415 3e3
 FR BND t_2_415
 FR BND th_2_416
 LO BND da_2_416 -3e3
 UP BND da_2_416 3e3
 FR BND t_2_416
 FR BND th_2_417
 LO BND da_2_417 -3e3
 UP BND da_2_417 3e3
 FR BND t_2_417
 FR BND th_2_418
 LO BND da_2_418 -3e3
 UP BND da_2_418 3e3
 FR BND t_2_418
 FR BND th_2_419
 LO BND da_2_419 -3e3
 UP BND da_2_419 3e3
 FR BND t_2_419
 FR BND th_2_420
 LO BND da_2_420 -3e3
 UP BND da_2_420 3e3
 FR BND t_2_420
 FR BND th_2_421
 LO BND da_2_421 -3e3
 UP BND da_2_421 3e3
 FR BND t_2_421
 FR BND th_2_422
 LO BND da_2_422 -3e3
 UP BND da_2_422 3e3
 FR BND t_2_422
 FR BND th_2_423
 LO BND da_2_423 -3e3
 UP BND da_2_423 3e3
 FR BND t_2_423
 FR BND th_2_424
 LO BND da_2_424 -3e3
 UP BND da_2_424 3e3
 FR BND t_2_424
 FR BND th_2_425
 LO BND da_2_425 -3e3
 UP BND da_2_425 3e3
 FR BND t_2_425
 FR BND th_2_426
 LO BND da_2_426 -3e3
 UP BND da_2_426 3e3
 FR BND t_2_426
 FR BND th_2_427
 LO BND da_2_427 -3e3
 UP BND da_2_427 3e3
 FR BND t_2_427
 FR BND th_2_428
 LO BND da_2_428 -3e3
 UP BND da_2_428 3e3
 FR BND t_2_428
 FR BND th_2_429
 LO BND da_2_429 -3e3
 UP BND da_2_429 3e3
 FR BND t_2_429
 FR BND th_2_430
 LO BND da_2_430 -3e3
 UP BND da_2_430 3e3
 FR BND t_2_430
 FR BND th_2_431
 LO BND da_2_431 -3e3
 UP BND da_2_431 3e3
 FR BND t_2_431
 FR BND th_2_432
 LO BND da_2_432 -3e3
 UP BND da_2_432 3e3
 FR BND t_2_432
 FR BND th_2_433
 LO BND da_2_433 -3e3
 UP BND da_2_433 3e3
 FR BND t_2_433
 FR BND th_2_434
 LO BND da_2_434 -3e3
 UP BND da_2_434 3e3
 FR BND t_2_434
 FR BND th_2_435
 LO BND da_2_435 -3e3
 UP BND da_2_435 3e3
 FR BND t_2_435
 FR BND th_2_436
 LO BND da_2_436 -3e3
 UP BND da_2_436 3e3
 FR BND t_2_436
 FR BND th_2_437
 LO BND da_2_437 -3e3
 UP BND da_2_437 3e3
 FR BND t_2_437
 FR BND th_2_438
 LO BND da_2_438 -3e3
 UP BND da_2_438 3e3
 FR BND t_2_438
 FR BND th_2_439
 LO BND da_2_439 -3e3
 UP BND da_2_439 3e3
 FR BND t_2_439
 FR BND th_2_440
 LO BND da_2_440 -3e3
 UP BND da_2_440 3e3
 FR BND t_2_440
 FR BND th_2_441
 LO BND da_2_441 -3e3
 UP BND da_2_441 3e3
 FR BND t_2_441
 FR BND th_2_442
 LO BND da_2_442 -3e3
 UP BND da_2_442 3e3
 FR BND t_2_442
 FR BND th_2_443
 LO BND da_2_443 -3e3
 UP BND da_2_443 3e3
 FR BND t_2_443
 FR BND th_2_444
 LO BND da_2_444 -3e3
 UP BND da_2_444 3e3
 FR BND t_2_444
 FR BND th_2_445
 LO BND da_2_445 -3e3
 UP BND da_2_445 3e3
 FR BND t_2_445
 FR BND th_2_446
 LO BND da_2_446 -3e3
 UP BND da_2_446 3e3
 FR BND t_2_446
 FR BND th_2_447
 LO BND da_2_447 -3e3
 UP BND da_2_447 3e3
 FR BND t_2_447
 FR BND th_2_448
 LO BND da_2_448 -3e3
 UP BND da_2_448 3e3
 FR BND t_2_448
 FR BND th_2_449
 LO BND da_2_449 -3e3
 UP BND da_2_449 3e3
 FR BND t_2_449
 FR BND th_2_450
 LO BND da_2_450 -3e3
 UP BND da_2_450 3e3
 FR BND t_2_450
 FR BND th_2_451
 LO BND da_2_451 -3e3
 UP BND da_2_451 3e3
 FR BND t_2_451
 FR BND th_2_452
 LO BND da_2_452 -3e3
 UP BND da_2_452 3e3
 FR BND t_2_452
 FR BND th_2_453
 LO BND da_2_453 -3e3
 UP BND da_2_453 3e3
 FR BND t_2_453
 FR BND th_2_454
 LO BND da_2_454 -3e3
 UP BND da_2_454 3e3
 FR BND t_2_454
 FR BND th_2_455
 LO BND da_2_455 -3e3
 UP BND da_2_455 3e3
 FR BND t_2_455
 FR BND th_2_456
 LO BND da_2_456 -3e3
 UP BND da_2_456 3e3
 FR BND t_2_456
 FR BND th_2_457
 LO BND da_2_457 -3e3
 UP BND da_2_457 3e3
 FR BND t_2_457
 FR BND th_2_458
 LO BND da_2_458 -3e3
 UP BND da_2_458 3e3
 FR BND t_2_458
 FR BND th_2_459
 LO BND da_2_459 -3e3
 UP BND da_2_459 3e3
 FR BND t_2_459
 FR BND th_2_460
 FX BND da_2_460 0e0
 FR BND t_2_460
ENDATA
